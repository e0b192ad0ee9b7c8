#include "laserslam/io/options_yaml.h"

#include <gtest/gtest.h>

#include "support/test_support.h"

namespace laserslam {
namespace {

enum class Mode { kFast, kCareful };
inline std::array<std::pair<Mode, std::string_view>, 2> enum_names(Mode /*unused*/) {
  return {{{Mode::kFast, "fast"}, {Mode::kCareful, "careful"}}};
}

struct Inner {
  double size_m = 1.0;
  int count = 3;
  template <typename V>
  void visit(V& v) {
    v("size_m", size_m);
    v("count", count);
  }
  void validate() const {}
};

struct Outer {
  bool enabled = false;
  std::string name = "x";
  Mode mode = Mode::kFast;
  std::size_t particles = 30;
  std::vector<double> speeds = {1.0};
  Inner inner;
  template <typename V>
  void visit(V& v) {
    v("enabled", enabled);
    v("name", name);
    v("mode", mode);
    v("particles", particles);
    v("speeds", speeds);
    v("inner", inner);
  }
  void validate() const {}
};

using testing::TemporaryDirectory;
using testing::write_text_file;

TEST(OptionsYaml, LoadsEveryFieldKindAndKeepsAbsentDefaults) {
  TemporaryDirectory dir;
  write_text_file(dir / "o.yaml",
                  "enabled: true\nname: corridor\nmode: careful\nspeeds: [0.5, 2.0]\n"
                  "inner:\n  size_m: 0.25\n");
  Outer options;
  load_options_file(dir / "o.yaml", options);
  EXPECT_TRUE(options.enabled);
  EXPECT_EQ(options.name, "corridor");
  EXPECT_EQ(options.mode, Mode::kCareful);
  EXPECT_EQ(options.particles, 30U);
  EXPECT_EQ(options.speeds, (std::vector<double>{0.5, 2.0}));
  EXPECT_DOUBLE_EQ(options.inner.size_m, 0.25);
  EXPECT_EQ(options.inner.count, 3);
}

TEST(OptionsYaml, UnknownKeyNamesFileLineAndDottedKey) {
  TemporaryDirectory dir;
  const auto path = dir / "o.yaml";
  write_text_file(path, "enabled: true\ninner:\n  size_mm: 2\n");
  Outer options;
  try {
    load_options_file(path, options);
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              path.string() + ":3: inner.size_mm: unknown option (did you mean 'inner.size_m'?)");
  }
}

TEST(OptionsYaml, UnknownOverrideSuggestsTheKeyItWasMovedTo) {
  Outer options;
  try {
    set_option(options, "count=4");  // count lives in inner
    FAIL();
  } catch (const ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("did you mean 'inner.count'?"), std::string::npos)
        << error.what();
  }
}

TEST(OptionsYaml, MalformedValuesAreRejected) {
  TemporaryDirectory dir;
  const auto path = dir / "o.yaml";
  Outer options;
  write_text_file(path, "particles: lots\n");
  EXPECT_THROW(load_options_file(path, options), InputError);
  write_text_file(path, "particles: -3\n");
  try {
    load_options_file(path, options);
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()), path.string() + ":1: particles: must be >= 0, got -3");
  }
  write_text_file(path, "mode: reckless\n");
  try {
    load_options_file(path, options);
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              path.string() + ":1: mode: 'reckless' is not one of: fast, careful");
  }
}

TEST(OptionsYaml, CommandLineOverrides) {
  Outer options;
  set_option(options, "inner.count=7");
  set_option(options, "mode=careful");
  set_option(options, "speeds=[1, 2, 3]");
  EXPECT_EQ(options.inner.count, 7);
  EXPECT_EQ(options.mode, Mode::kCareful);
  EXPECT_EQ(options.speeds.size(), 3U);
  EXPECT_THROW(set_option(options, "inner.nope=1"), ConfigError);
  EXPECT_THROW(set_option(options, "inner=1"), ConfigError);
  EXPECT_THROW(set_option(options, "novalue"), ConfigError);
  EXPECT_THROW(set_option(options, "inner.count=abc"), ConfigError);
}

TEST(OptionsYaml, DumpReadsBackToTheSameOptions) {
  Outer options;
  options.name = "room";
  options.inner.size_m = 0.125;
  options.mode = Mode::kCareful;
  TemporaryDirectory dir;
  write_text_file(dir / "dump.yaml", options_to_yaml(options));
  Outer read;
  load_options_file(dir / "dump.yaml", read);
  EXPECT_EQ(read.name, "room");
  EXPECT_DOUBLE_EQ(read.inner.size_m, 0.125);
  EXPECT_EQ(read.mode, Mode::kCareful);
}

}  // namespace
}  // namespace laserslam
