#include "reduced_run.hpp"

#include <cmath>
#include <limits>

#include "kernel/tsuji_damping.hpp"
#include "reduce/rate_variables.hpp"
#include "stats/bulk_friction.hpp"
#include "stats/steady_value.hpp"

namespace orowan::reduce {

ReducedRun reduce_run(const ShearRun& run, const RecordedSeries& series,
                      const kernel::Material& material, const ReductionSettings& settings) {
  ReducedRun reduced;
  reduced.id = run.id;
  reduced.run_row = static_cast<std::int64_t>(run.run_row);
  reduced.cells_x = run.cells_x;
  reduced.rows = run.rows;
  reduced.alpha = run.alpha;
  reduced.shear_rate = run.shear_rate;
  reduced.friction = run.friction;
  reduced.restitution = run.restitution;
  reduced.mobile_count = run.mobile_count;

  const double fraction = settings.window_fraction;
  const std::size_t length = series.sigma_yy().size();
  const std::size_t begin = stats::steady_window_begin(length, fraction);
  reduced.records = static_cast<std::int64_t>(length);
  reduced.window_records = static_cast<std::int64_t>(length - begin);
  reduced.window_fraction = fraction;
  reduced.window_start_strain = series.strain().at(begin);

  const stats::SteadyValue sigma_xx = stats::steady_value(series.sigma_xx(), fraction);
  const stats::SteadyValue sigma_yy = stats::steady_value(series.sigma_yy(), fraction);
  const stats::SteadyValue sigma_xy = stats::steady_value(series.sigma_xy(), fraction);
  const stats::SteadyValue deficit = stats::steady_value(series.coordination_deficit(), fraction);
  reduced.sigma_xx = sigma_xx;
  reduced.sigma_yy = sigma_yy;
  reduced.sigma_xy = sigma_xy;
  reduced.coordination_deficit = deficit;

  const double alpha_three_halves = std::pow(run.alpha, 1.5);
  reduced.scaled_deficit = scaled_deficit(deficit.mean, run.alpha);
  reduced.scaled_deficit_error = alpha_three_halves * deficit.error;

  reduced.dislocation_speed = run.dislocation_speed;
  reduced.sound_speed = run.sound_speed;
  reduced.velocity_ratio = run.dislocation_speed / run.sound_speed;
  reduced.kappa = kernel::tsuji_kappa(run.restitution);

  bool reliable = sigma_xx.reliable && sigma_yy.reliable && sigma_xy.reliable && deficit.reliable;
  const bool confined = sigma_yy.mean > 0.0;
  if (confined) {
    // mu_b = -sigma_xy / sigma_yy: the ratio of the means, not the mean of the ratio.
    const stats::SteadyValue ratio =
        stats::steady_bulk_friction(series.sigma_xy(), series.sigma_yy(), fraction);
    reduced.mu_b = ratio;
    reliable = reliable && ratio.reliable;
    reduced.inertial_number =
        inertial_number(run.shear_rate, material.diameter, sigma_yy.mean, material.density);
    reduced.inertial_number_error =
        reduced.inertial_number * sigma_yy.error / (2.0 * sigma_yy.mean);
  } else {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    reduced.mu_b.mean = reduced.mu_b.error = nan;
    reduced.inertial_number = reduced.inertial_number_error = nan;
    reliable = false;
  }
  reduced.errors_reliable = reliable;
  reduced.time_step = run.time_step;

  const Validity validity =
      assess_validity(run, series, begin, reduced.mu_b.mean, material, settings.validity);
  reduced.mu_b_wall = validity.mu_b_wall;
  reduced.mu_b_wall_error = validity.mu_b_wall_error;
  reduced.wall_mismatch = validity.wall_mismatch;
  reduced.wall_mismatch_error = validity.wall_mismatch_error;
  reduced.stress_asymmetry = validity.stress_asymmetry;
  reduced.stress_asymmetry_error = validity.stress_asymmetry_error;
  reduced.rotational_energy_fraction = validity.rotational_energy_fraction;
  reduced.time_step_over_spin_bound = validity.time_step_over_spin_bound;
  reduced.numerically_valid = validity.numerically_valid;
  reduced.validity_reason = validity.validity_reason;

  const DislocationGlide glide = measure_glide(run, series, begin, settings.regime);
  reduced.v_d_measured = glide.v_d_measured;
  reduced.v_d_measured_error = glide.v_d_measured_error;
  reduced.v_d_measured_over_orowan = glide.v_d_measured_over_orowan;
  reduced.v_d_measured_over_orowan_error = glide.v_d_measured_over_orowan_error;
  reduced.dislocations = glide.dislocations;
  reduced.passes = glide.passes;
  reduced.measured_single_dislocation = glide.measured_single_dislocation;
  reduced.single_dislocation =
      confined && single_dislocation(reduced.scaled_deficit, settings.regime_threshold);
  return reduced;
}

}  // namespace orowan::reduce
