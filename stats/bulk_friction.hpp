#pragma once
// The bulk friction of a sheared layer, the study's stress ratio
//   mu_b = -sigma_xy / sigma_yy,
// with compressive stresses positive (sigma_yy > 0 under the confining wall) and sigma_xy < 0
// when the top wall drives the layer in +x. This is the one place mu_b is defined: the reducer,
// the engine's adaptive stopping rule, `orowan simulate`, the benchmarks and the LAMMPS
// comparisons all call it.

#include <span>

#include "stats/steady_value.hpp"

namespace orowan::stats {

// mu_b of one pair of stresses [Pa] (an instantaneous value, e.g. one record).
inline double bulk_friction(double sigma_xy, double sigma_yy) {
  return -sigma_xy / sigma_yy;
}

// The steady mu_b of two recorded series over their final `fraction`: the ratio of the means,
// not the mean of the ratio, with the delta-method error of steady_ratio (which a sign change
// leaves unchanged).
SteadyValue steady_bulk_friction(std::span<const double> sigma_xy, std::span<const double> sigma_yy,
                                 double fraction);

}  // namespace orowan::stats
