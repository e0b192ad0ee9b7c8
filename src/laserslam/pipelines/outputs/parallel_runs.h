#pragma once

#include <cstddef>
#include <functional>

#include "laserslam/common/progress.h"

namespace laserslam {

// Runs run(i) for every i in [0, count) on up to `threads` worker threads (0: all cores), with
// oneTBB, and reports each finished index through `progress` (done of count), one call at a
// time. run(i) must depend on no other index's work and write only its own results: they are
// then the same for any thread count and any order (the experiments' runs over seeds).
void run_in_parallel(std::size_t count, std::size_t threads,
                     const std::function<void(std::size_t)>& run,
                     const ProgressCallback& progress = {});

}  // namespace laserslam
