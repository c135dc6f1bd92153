#include "scene.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "kernel/parameter_ranges.hpp"
#include "stability.hpp"

namespace orowan::kernel {
namespace {

void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument(message);
}

// "alpha = 0.7: must be in (0, 0.5)": the parameter, its value and its range.
void require_in(const ParameterRange& range, double value) {
  require(range.contains(value), fmt::format("{} = {}: {}", range.key, value, range.expectation()));
}

}  // namespace

void validate(const Scene& scene, bool allow_unstable_time_step) {
  const Material& m = scene.material;
  require_in(parameter::density, m.density);
  require_in(parameter::diameter, m.diameter);
  require_in(parameter::youngs_modulus, m.youngs_modulus);
  require_in(parameter::poisson_ratio, m.poisson_ratio);
  const BicrystalShape& s = scene.shape;
  require_in(parameter::cells_x, s.cells_x);
  require_in(parameter::rows, s.rows);
  require(s.rows % 2 == 0, fmt::format("N_y = {}: must be even (two equal half-crystals)", s.rows));
  require_in(parameter::alpha, s.alpha);
  require_in(parameter::restitution, scene.restitution);
  require_in(parameter::skin, scene.skin_fraction);
  require_in(parameter::time_step, scene.time_step);
  if (!allow_unstable_time_step) {
    const double bound = max_stable_time_step(m, s.alpha);
    require(scene.time_step <= bound,
            fmt::format("time_step = {:.4g} s exceeds the stability bound {:.4g} s (Hertz contact "
                        "time at overlap alpha d = {} d, divided by 5); use a smaller time step",
                        scene.time_step, bound, s.alpha));
  }
}

void validate(const ShearSettings& settings) {
  require_in(parameter::shear_rate, settings.shear_rate);
  require_in(parameter::friction, settings.friction);
}

void validate_step_count(const std::string& name, long steps) {
  require(steps >= 0, fmt::format("{} = {}: must be >= 0", name, steps));
}

}  // namespace orowan::kernel
