#include "reduce/validity.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "kernel/stability.hpp"
#include "stats/steady_value.hpp"

namespace orowan::reduce {
namespace {

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();

bool all_finite(std::span<const double> values) {
  for (const double v : values)
    if (!std::isfinite(v)) return false;
  return true;
}

void add_reason(std::string& reasons, const std::string& reason) {
  reasons += (reasons.empty() ? "" : "; ") + reason;
}

}  // namespace

Validity assess_validity(const ShearRun& run, const RecordedSeries& series, std::size_t begin,
                         double mu_b, const kernel::Material& material,
                         const ValidityThresholds& thresholds) {
  Validity validity;
  const double nan = std::nan("");
  validity.time_step_over_spin_bound =
      run.friction > 0.0
          ? run.time_step / kernel::max_stable_spin_time_step(material, run.alpha, run.restitution)
          : 0.0;

  const std::size_t length = series.sigma_yy().size();
  const auto window = [begin, length](const std::vector<double>& column) {
    // A column the series does not hold (e.g. built by hand) reads as not measured.
    if (column.size() != length) return std::span<const double>(&nan_value, 1);
    return std::span<const double>(column).subspan(begin);
  };
  const std::span<const double> yy = window(series.sigma_yy()), xy = window(series.sigma_xy()),
                                yx = window(series.sigma_yx()), fx = window(series.wall_force_x()),
                                kinetic = window(series.kinetic_energy()),
                                rotational = window(series.rotational_kinetic_energy());
  if (!all_finite(yx) || !all_finite(fx) || !all_finite(rotational) || !all_finite(kinetic)) {
    validity.mu_b_wall = validity.wall_mismatch = validity.stress_asymmetry = nan;
    validity.rotational_energy_fraction = nan;
    validity.validity_reason =
        "not measured (the store lacks sigma_yx, wall_force_x or the "
        "rotational kinetic energy: written before they were recorded)";
    return validity;
  }

  const std::size_t n = yy.size();
  const double layers = static_cast<double>(run.rows);
  const double traction_to_virial = layers / (layers + 1.0);  // N_y / (N_y + 1)
  const double area = run.length * run.depth;                 // L d
  std::vector<double> traction(n), mismatch(n), asymmetry(n);
  for (std::size_t k = 0; k < n; ++k) {
    traction[k] = -fx[k] / area;  // the x traction the material exerts against the wall [Pa]
    mismatch[k] = traction_to_virial * traction[k] + yx[k];
    asymmetry[k] = xy[k] - yx[k];
  }
  const stats::SteadyValue wall = stats::steady_ratio(traction, yy, 1.0);
  const stats::SteadyValue wall_mismatch = stats::steady_ratio(mismatch, yy, 1.0);
  const stats::SteadyValue stress_asymmetry = stats::steady_ratio(asymmetry, yy, 1.0);
  validity.mu_b_wall = wall.mean;
  validity.mu_b_wall_error = wall.error;
  validity.wall_mismatch = wall_mismatch.mean;
  validity.wall_mismatch_error = wall_mismatch.error;
  validity.stress_asymmetry = stress_asymmetry.mean;
  validity.stress_asymmetry_error = stress_asymmetry.error;
  double kinetic_sum = 0.0, rotational_sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    kinetic_sum += kinetic[k];
    rotational_sum += rotational[k];
  }
  validity.rotational_energy_fraction = kinetic_sum > 0.0 ? rotational_sum / kinetic_sum : 0.0;

  // A consistency measure passes when it is within its noise or small against mu_b.
  const auto passes = [&](const stats::SteadyValue& value, double relative, double absolute) {
    const double tolerance =
        std::max({thresholds.error_multiple * value.error, relative * std::abs(mu_b), absolute});
    return std::abs(value.mean) <= tolerance;
  };
  std::string reasons;
  if (!std::isfinite(mu_b)) add_reason(reasons, "mu_b undefined (sigma_yy <= 0)");
  if (!passes(wall_mismatch, thresholds.mismatch_relative, thresholds.mismatch_absolute)) {
    add_reason(reasons, fmt::format("wall traction disagrees with the virial: "
                                    "N_y/(N_y+1) mu_b_wall = {:.4g}, -sigma_yx/sigma_yy = {:.4g} "
                                    "(mismatch {:.3g} +- {:.2g})",
                                    traction_to_virial * wall.mean,
                                    traction_to_virial * wall.mean - wall_mismatch.mean,
                                    wall_mismatch.mean, wall_mismatch.error));
  }
  if (!passes(stress_asymmetry, thresholds.asymmetry_relative, thresholds.asymmetry_absolute)) {
    add_reason(reasons, fmt::format("stress asymmetry {:.3g} +- {:.2g} (mu_b {:.4g}): contact "
                                    "torques unbalanced",
                                    stress_asymmetry.mean, stress_asymmetry.error, mu_b));
  }
  if (validity.rotational_energy_fraction > thresholds.max_rotational_energy_fraction) {
    add_reason(reasons, fmt::format("rotational share of the kinetic energy {:.2f} > {:.2f}",
                                    validity.rotational_energy_fraction,
                                    thresholds.max_rotational_energy_fraction));
  }
  if (validity.time_step_over_spin_bound > thresholds.max_time_step_over_spin_bound) {
    add_reason(reasons, fmt::format("time step {:.3g} x the spin bound dt_spin",
                                    validity.time_step_over_spin_bound));
  }
  validity.numerically_valid = reasons.empty();
  validity.validity_reason = reasons;
  return validity;
}

}  // namespace orowan::reduce
