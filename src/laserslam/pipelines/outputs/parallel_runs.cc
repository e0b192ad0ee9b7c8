#include "laserslam/pipelines/outputs/parallel_runs.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <mutex>

namespace laserslam {

void run_in_parallel(std::size_t count, std::size_t threads,
                     const std::function<void(std::size_t)>& run,
                     const ProgressCallback& progress) {
  std::atomic<std::size_t> done{0};
  std::mutex progress_mutex;
  tbb::task_arena arena(threads == 0 ? tbb::task_arena::automatic : static_cast<int>(threads));
  arena.execute([&] {
    // One index per task: the runs are long and of unequal length.
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, count, 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          for (std::size_t i = range.begin(); i < range.end(); ++i) {
            run(i);
            const std::size_t finished = ++done;
            if (!progress) continue;
            const std::lock_guard<std::mutex> lock(progress_mutex);
            progress({finished, count, static_cast<double>(finished) / static_cast<double>(count)});
          }
        });
  });
}

}  // namespace laserslam
