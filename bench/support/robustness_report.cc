#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "laserslam/io/atomic_file.h"
#include "laserslam/io/number_format.h"
#include "support/robustness_suite.h"

namespace laserslam::bench {
namespace {

const Finished* find(const std::vector<Finished>& all, const std::string& id) {
  for (const Finished& f : all) {
    if (f.run.id == id) return &f;
  }
  return nullptr;
}

double ate(const Finished& f) { return f.outcome.number("ate_rmse_m"); }

bool passed(const Finished& f) {
  return f.error.empty() && f.outcome.contains("passed") &&
         std::get<bool>(f.outcome.values().at("passed"));
}

// A cell: ATE (odometry ATE), bold when it fails its bound.
std::string noisy_cell(const Finished* f) {
  if (f == nullptr) return "–";
  if (!f->error.empty()) return "**" + f->error + "**";
  const std::string text = format_fixed(ate(*f), 3) + " (" +
                           format_fixed(f->outcome.number("odometry_ate_rmse_m"), 2) + ")";
  return passed(*f) ? text : "**" + text + "**";
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

void noisy_tables(std::ostream& md, const Arguments& a, const std::vector<Finished>& all) {
  std::set<std::string> logs;
  for (const Finished& f : all) {
    if (f.run.group == "noisy") logs.insert(f.run.log_name);
  }
  if (logs.empty()) return;
  for (const std::string& method : a.methods) {
    md << "\n### Noisy corrected logs, `--method " << method
       << "`: ATE m (odometry ATE m), bold = fails ATE ≤ " << format_fixed(kAteBoundM, 2)
       << " m and ≤ odometry / " << format_fixed(kOdometryRatio, 0) << "\n\n| log | level |";
    for (const int seed : a.noise_seeds) md << " seed " << seed << " |";
    md << " worst |\n|---|---|";
    for (std::size_t i = 0; i <= a.noise_seeds.size(); ++i) md << "---|";
    md << "\n";
    for (const std::string& log : logs) {
      for (const std::string& level : a.levels) {
        md << "| " << log << " | " << level << " |";
        double worst = 0.0;
        for (const int seed : a.noise_seeds) {
          const Finished* f =
              find(all, log + "-s" + std::to_string(seed) + "-" + level + "-" + method);
          md << " " << noisy_cell(f) << " |";
          if (f != nullptr && f->error.empty()) worst = std::max(worst, ate(*f));
        }
        md << " " << format_fixed(worst, 3) << " |\n";
      }
    }
  }
}

void particle_table(std::ostream& md, const Arguments& a, const std::vector<Finished>& all) {
  std::set<std::string> logs;
  for (const Finished& f : all) {
    if (f.run.group == "particles") logs.insert(f.run.log_name);
  }
  if (logs.empty()) return;
  md << "\n### Particles (`--method filter`, noise seed " << a.noise_seeds.front()
     << ", default level): ATE m\n\n| log |";
  for (const std::size_t n : a.particle_counts) md << " " << n << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < a.particle_counts.size(); ++i) md << "---|";
  md << "\n";
  for (const std::string& log : logs) {
    md << "| " << log << " |";
    for (const std::size_t n : a.particle_counts) {
      const Finished* f = find(all, log + "-p" + std::to_string(n));
      md << " " << (f != nullptr && f->error.empty() ? format_fixed(ate(*f), 3) : "–") << " |";
    }
    md << "\n";
  }
}

void raw_table(std::ostream& md, const Arguments& a, const std::vector<Finished>& all) {
  bool any = false;
  for (const Finished& f : all) any = any || f.run.group == "raw";
  if (!any) return;
  md << "\n### Raw logs, relation error (Kümmerle et al. 2009), translational mean m per filter "
        "seed; CPU s (user + sys) and peak RSS MiB of the worst seed's run\n\n"
        "| log | method | seeds | median m | worst m | CPU s | wall s | RSS MiB |\n"
        "|---|---|---|---|---|---|---|---|\n";
  for (const char* log : {"csail", "aces", "intel"}) {
    for (const std::string& method : a.methods) {
      std::vector<double> errors;
      std::string seeds;
      const Finished* worst = nullptr;
      for (const Finished& f : all) {
        if (f.run.group != "raw" || f.run.log_name != log || f.run.method != method) continue;
        if (!f.error.empty()) {
          seeds += " failed";
          continue;
        }
        const double e = f.outcome.number("relation_translation_error_mean_m");
        errors.push_back(e);
        seeds += " " + format_fixed(e, 4);
        if (worst == nullptr || e > worst->outcome.number("relation_translation_error_mean_m")) {
          worst = &f;
        }
      }
      if (worst == nullptr) continue;
      md << "| " << log << " | " << method << " |" << seeds << " | "
         << format_fixed(median(errors), 4) << " | "
         << format_fixed(*std::max_element(errors.begin(), errors.end()), 4) << " | "
         << format_fixed(worst->cpu_s, 1) << " | "
         << format_fixed(worst->outcome.number("wall_time_s"), 1) << " | "
         << format_fixed(worst->rss_mib, 0) << " |\n";
    }
  }
}

// Every run that missed its bound: its map beside the picture that ships with the reference.
void failure_list(std::ostream& md, const std::vector<Finished>& all) {
  bool any = false;
  for (const Finished& f : all) {
    if (f.run.group == "raw" || passed(f)) continue;
    if (!any)
      md << "\n### Runs that miss their bound: our map, and the reference's own picture\n\n";
    any = true;
    md << "- " << f.run.id << ": "
       << (f.error.empty() ? "failures/" + f.run.id + "/map.png" : f.error);
    if (!f.run.reference_image.empty()) md << " beside " << f.run.reference_image.string();
    md << "\n";
  }
}

Metrics summary(const std::vector<Finished>& all) {
  Metrics metrics;
  std::size_t noisy = 0;
  std::size_t noisy_passed = 0;
  std::size_t failed = 0;
  double worst = 0.0;
  for (const Finished& f : all) {
    if (!f.error.empty()) {
      ++failed;
      continue;
    }
    for (const auto& [key, value] : f.outcome.values()) {
      if (key.ends_with("_m") || key.ends_with("_deg") || key.ends_with("_s") || key == "passed") {
        const std::string name = f.run.id + "_" + key;
        std::visit([&](const auto& v) { metrics.set(name, v); }, value);
      }
    }
    metrics.set(f.run.id + "_cpu_s", f.cpu_s);
    metrics.set(f.run.id + "_peak_rss_mib", f.rss_mib);
    if (f.run.group != "noisy") continue;
    ++noisy;
    if (passed(f)) ++noisy_passed;
    worst = std::max(worst, ate(f));
  }
  metrics.set("noisy_runs", noisy);
  metrics.set("noisy_runs_passed", noisy_passed);
  metrics.set("noisy_worst_ate_m", worst);
  metrics.set("runs_failed", failed);
  return metrics;
}

}  // namespace

void write_report(const Arguments& arguments, const std::vector<Finished>& finished) {
  std::ostringstream md;
  md << "# Robustness suite\n\n`bench/robustness_runner`";
  for (const std::string& set : arguments.sets) md << " --set " << set;
  md << "; " << finished.size() << " runs.\n";
  noisy_tables(md, arguments, finished);
  particle_table(md, arguments, finished);
  raw_table(md, arguments, finished);
  failure_list(md, finished);
  AtomicFile report(arguments.out / "report.md");
  report.stream() << md.str();
  report.commit();
  summary(finished).write(arguments.out);
}

}  // namespace laserslam::bench
