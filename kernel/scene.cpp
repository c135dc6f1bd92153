#include "scene.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "stability.hpp"

namespace orowan::kernel {
namespace {

void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument(message);
}

}  // namespace

void validate(const Scene& scene, bool allow_unstable_time_step) {
  const Material& m = scene.material;
  require(m.density > 0.0, fmt::format("density = {}: must be > 0 [kg/m^3]", m.density));
  require(m.diameter > 0.0, fmt::format("diameter = {}: must be > 0 [m]", m.diameter));
  require(m.youngs_modulus > 0.0,
          fmt::format("youngs_modulus = {}: must be > 0 [Pa]", m.youngs_modulus));
  require(m.poisson_ratio > -1.0 && m.poisson_ratio < 0.5,
          fmt::format("poisson_ratio = {}: must be in (-1, 0.5)", m.poisson_ratio));
  const BicrystalShape& s = scene.shape;
  require(s.cells_x >= 4, fmt::format("N_x = {}: must be >= 4", s.cells_x));
  require(s.rows >= 2, fmt::format("N_y = {}: must be >= 2", s.rows));
  require(s.rows % 2 == 0, fmt::format("N_y = {}: must be even (two equal half-crystals)", s.rows));
  require(s.alpha > 0.0 && s.alpha < 0.5,
          fmt::format("alpha = {}: must be in (0, 0.5) (overlap in units of d)", s.alpha));
  require(scene.restitution > 0.0 && scene.restitution <= 1.0,
          fmt::format("restitution e = {}: must be in (0, 1]", scene.restitution));
  require(scene.skin_fraction > 0.0 && scene.skin_fraction <= 1.0,
          fmt::format("skin = {} d: must be in (0, 1] d", scene.skin_fraction));
  require(scene.time_step > 0.0, fmt::format("time_step = {}: must be > 0 [s]", scene.time_step));
  if (!allow_unstable_time_step) {
    const double bound = max_stable_time_step(m, s.alpha);
    require(scene.time_step <= bound,
            fmt::format("time_step = {:.4g} s exceeds the stability bound {:.4g} s (Hertz contact "
                        "time at overlap alpha d = {} d, divided by 5); use a smaller time step",
                        scene.time_step, bound, s.alpha));
  }
}

void validate(const ShearSettings& settings) {
  require(settings.shear_rate >= 0.0 && std::isfinite(settings.shear_rate),
          fmt::format("shear_rate = {}: must be >= 0 [1/s]", settings.shear_rate));
  require(settings.friction >= 0.0 && std::isfinite(settings.friction),
          fmt::format("friction mu_p = {}: must be >= 0", settings.friction));
}

void validate_step_count(const std::string& name, long steps) {
  require(steps >= 0, fmt::format("{} = {}: must be >= 0", name, steps));
}

}  // namespace orowan::kernel
