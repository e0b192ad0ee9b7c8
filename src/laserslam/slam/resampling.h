#pragma once

#include <cstddef>
#include <vector>

#include "laserslam/common/random.h"

namespace laserslam {

// Effective sample size of normalised weights, N_eff = 1 / Σ w_i² (Grisetti et al. 2007,
// Sec. V, after Doucet): N for uniform weights, 1 when one particle holds all the weight.
double effective_sample_size(const std::vector<double>& weights);

// Low-variance (systematic) resampling (Thrun et al., "Probabilistic Robotics", Table 4.4): one
// uniform draw r in [0, 1/N), then the particles at the N points r + m/N of the cumulative
// weight. Each particle i is drawn floor(N·w_i) or ceil(N·w_i) times, in order. `weights` must
// be normalised. Returns the index of the particle each new particle copies.
std::vector<std::size_t> low_variance_resample(const std::vector<double>& weights, Rng& rng);

}  // namespace laserslam
