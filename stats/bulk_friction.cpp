#include "stats/bulk_friction.hpp"

namespace orowan::stats {

SteadyValue steady_bulk_friction(std::span<const double> sigma_xy, std::span<const double> sigma_yy,
                                 double fraction) {
  SteadyValue ratio = steady_ratio(sigma_xy, sigma_yy, fraction);
  // -(a/b) is exactly -a/b in IEEE arithmetic, and the error of -r is the error of r.
  ratio.mean = -ratio.mean;
  return ratio;
}

}  // namespace orowan::stats
