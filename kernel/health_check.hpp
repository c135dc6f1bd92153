#pragma once
// The blow-up detector: every test that stops a run (Simulation keeps the first Failure and
// advances no further). Three moments of the step look at the state:
//   - after the drift and the wall's move, every step: a non-finite position (NaN or inf; the
//     largest displacement since the list was built, which the drift computes anyway, is not
//     below the largest double);
//   - before a neighbour-list rebuild: a mobile particle more than one diameter outside the
//     walls (it escaped the layer);
//   - on recording steps, from the observables: non-finite energy or stress, an overlap beyond
//     HealthLimits::max_overlap_fraction d, or a coordination below min_coordination (the
//     bounds and why, failure.hpp).

#include <fmt/format.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>

#include "failure.hpp"
#include "observables.hpp"
#include "particles.hpp"

namespace orowan::kernel {

inline std::optional<Failure> check_positions(long step, double max_displacement_squared) {
  if (max_displacement_squared < std::numeric_limits<double>::max()) return std::nullopt;
  return Failure{step, "non-finite position (NaN or inf)"};
}

// The mobile particles must stay within [-d, H + d] in y (H the box height [m], d the diameter).
inline std::optional<Failure> check_escape(long step, const Particles& particles, double height,
                                           double diameter) {
  for (std::size_t i = particles.mobile_begin; i < particles.mobile_end; ++i) {
    const double y = particles.y[i];
    if (y < -diameter || y > height + diameter) {
      return Failure{step,
                     fmt::format("particle {} escaped the walls (y = {:.3g} d)", i, y / diameter)};
    }
  }
  return std::nullopt;
}

inline std::optional<Failure> check_observables(const Observables& o, const HealthLimits& limits,
                                                double diameter) {
  const double d = diameter;
  if (!std::isfinite(o.kinetic_energy) || !std::isfinite(o.sigma_yy) ||
      !std::isfinite(o.sigma_xy)) {
    return Failure{o.step, "non-finite state (NaN or inf in energy or stress)"};
  }
  if (o.max_overlap > limits.max_overlap_fraction * d) {
    return Failure{o.step, fmt::format("overlap {:.3g} d exceeds the physical bound {:.3g} d",
                                       o.max_overlap / d, limits.max_overlap_fraction)};
  }
  if (o.coordination < limits.min_coordination) {
    return Failure{o.step, fmt::format("contact network lost (Z = {:.3g} < {:.3g})", o.coordination,
                                       limits.min_coordination)};
  }
  return std::nullopt;
}

}  // namespace orowan::kernel
