#pragma once
// Steady value of a recorded observable: the mean over the final fraction of its series, with
// a block-averaged standard error (block_average.hpp).
//
// The window is the last ceil(fraction * n) of the n recorded values (at least 2): the start of
// a shear run is a transient (the wall starts, the dislocation starts gliding) that the default
// fraction 0.2 leaves out for the study's run lengths.

#include <cstddef>
#include <span>

#include "stats/block_average.hpp"

namespace orowan::stats {

struct SteadyValue {
  double mean = 0.0;
  double error = 0.0;          // standard error of the mean
  std::size_t block_size = 0;  // samples per block of the chosen blocking level
  bool reliable = false;       // see BlockAverage::reliable
};

// First index of the final `fraction` (0 < fraction <= 1) of a series of `length` values.
std::size_t steady_window_begin(std::size_t length, double fraction);

// Mean and error of `series` over its final `fraction`.
SteadyValue steady_value(std::span<const double> series, double fraction);

// Ratio of two steady means, r = <numerator> / <denominator>, with the error of the ratio
// from the delta method applied sample by sample: to first order r_hat - r equals the mean of
//   w_t = (numerator_t - r denominator_t) / <denominator>,
// so the block-averaged error of w is the error of r, including the correlation between the
// two observables and their autocorrelation (cross-correlated noise in sigma_xy and sigma_yy
// cancels in the ratio, which independent error propagation would miss).
SteadyValue steady_ratio(std::span<const double> numerator, std::span<const double> denominator,
                         double fraction);

}  // namespace orowan::stats
