// `orowan simulate`: one relaxation and one shear run of the bicrystal, without MPI or a
// campaign. Prints the steady stress ratio (and, with --energy-balance, the energy balance of the
// shear run, kernel/energy_balance.hpp) and writes the recorded series to an HDF5 file:
//   /series/<observable>   1-D float64, one entry per record (observables.hpp names)
//   /final/<field>         x, y, vx, vy, omega, contacts of the final configuration
//   attributes of /        the parameters (N_x, N_y, alpha, e, mu_p, shear_rate, dt, steps)

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "app/commands.hpp"
#include "app/parameter_validators.hpp"
#include "app/output_location.hpp"
#include "engine/store/recorded_series.hpp"
#include "hdf5/dataset.hpp"
#include "hdf5/file.hpp"
#include "kernel/observables.hpp"
#include "kernel/simulation.hpp"
#include "stats/bulk_friction.hpp"
#include "stats/steady_value.hpp"

namespace orowan::app {
namespace {

struct SimulateOptions {
  kernel::Scene scene;
  kernel::ShearSettings shear;
  long relaxation_steps = 100000;
  long shear_steps = 100000;
  long record_interval = 100;
  double steady_fraction = 0.2;
  bool allow_unstable_time_step = false;
  bool energy_balance = false;
  bool profile = false;
  std::string output = "simulate.h5";
};

// The recorded series, in the store's names and order (engine/store/recorded_series.hpp).
using engine::RecordedSeries;

const std::vector<double>& column(const RecordedSeries& series, std::string_view name) {
  const auto& names = store_layout::observables;
  const auto found = std::find(names.begin(), names.end(), name);
  return series.columns[static_cast<std::size_t>(found - names.begin())];
}

void write_output(const SimulateOptions& options, const kernel::Simulation& simulation,
                  const RecordedSeries& series) {
  const hdf5::File file = hdf5::File::create(options.output, hdf5::serial_file_access());
  const kernel::Scene& scene = options.scene;
  hdf5::write_attribute(file, "N_x", std::int64_t{scene.shape.cells_x});
  hdf5::write_attribute(file, "N_y", std::int64_t{scene.shape.rows});
  hdf5::write_attribute(file, "alpha", scene.shape.alpha);
  hdf5::write_attribute(file, "restitution", scene.restitution);
  hdf5::write_attribute(file, "friction", options.shear.friction);
  hdf5::write_attribute(file, "shear_rate", options.shear.shear_rate);
  hdf5::write_attribute(file, "time_step", scene.time_step);
  hdf5::write_attribute(file, "relaxation_steps", std::int64_t{options.relaxation_steps});
  hdf5::write_attribute(file, "shear_steps", std::int64_t{options.shear_steps});
  hdf5::write_attribute(file, "record_interval", std::int64_t{options.record_interval});
  const hdf5::Group series_group = hdf5::Group::create(file, "series");
  for (std::size_t k = 0; k < engine::observable_count; ++k) {
    hdf5::write_vector<double>(series_group, std::string(store_layout::observables[k]),
                               series.columns[k]);
  }
  const hdf5::Group final_group = hdf5::Group::create(file, "final");
  const kernel::Particles& p = simulation.particles();
  hdf5::write_vector<double>(final_group, "x", p.x);
  hdf5::write_vector<double>(final_group, "y", p.y);
  hdf5::write_vector<double>(final_group, "vx", p.vx);
  hdf5::write_vector<double>(final_group, "vy", p.vy);
  hdf5::write_vector<double>(final_group, "omega", p.omega);
  const std::vector<int> contacts = simulation.contact_numbers();
  hdf5::write_vector<std::int32_t>(final_group, "contacts",
                                   std::vector<std::int32_t>(contacts.begin(), contacts.end()));
}

// The energy balance of the shear run, W_wall = dK + dU_n + dU_t + D_n + D_t + residual.
void print_energy_balance(const kernel::EnergyBalance& b) {
  fmt::print("energy balance of the shear run ({} steps) [J]:\n", b.steps);
  const auto line = [](const char* name, double value) {
    fmt::print("  {:<42} {:+.6e}\n", name, value);
  };
  line("work done by the top wall W_wall", b.wall_work);
  line("kinetic energy change dK", b.kinetic_change);
  line("Hertz (normal elastic) energy change dU_n", b.normal_elastic_change);
  line("Mindlin spring energy change dU_t", b.tangential_elastic_change);
  line("normal Tsuji damping D_n", b.normal_damping);
  line("tangential dissipation D_t", b.tangential_dissipation);
  line("residual W_wall - (dK+dU_n+dU_t+D_n+D_t)", b.residual());
  if (b.wall_work != 0.0) {
    fmt::print("  residual / W_wall = {:.3g} (O(dt^2): velocity Verlet's energy error)\n",
               b.residual() / b.wall_work);
  }
}

// Time per phase of the step over both runs and its share of the total (kernel/phase_timers.hpp).
void print_phase_times(const kernel::PhaseTimers& timers) {
  const double total = timers.total();
  fmt::print("time per phase of the step (relaxation and shear):\n");
  fmt::print("  {:<16} {:>10} {:>7}\n", "phase", "time [s]", "share");
  for (std::size_t k = 0; k < timers.seconds.size(); ++k) {
    const double share = total > 0.0 ? 100.0 * timers.seconds[k] / total : 0.0;
    fmt::print("  {:<16} {:>10.3f} {:>6.1f}%\n", kernel::step_phase_names[k], timers.seconds[k],
               share);
  }
  fmt::print("  {:<16} {:>10.3f} {:>6.1f}%\n", "total", total, 100.0);
}

int simulate(const SimulateOptions& options) {
  kernel::validate(options.scene, options.allow_unstable_time_step);
  kernel::validate(options.shear);
  kernel::validate_step_count("relaxation_steps", options.relaxation_steps);
  kernel::validate_step_count("shear_steps", options.shear_steps);
  // Before the simulation, not after it: a bad -o would otherwise cost the whole run.
  if (const auto reason = unwritable_file_reason(options.output)) {
    spdlog::error("-o/--output {}: cannot write the time series there: {}", options.output,
                  *reason);
    return bad_input;
  }
  const auto clock_start = std::chrono::steady_clock::now();

  kernel::Simulation simulation(options.scene);
  if (options.profile) simulation.enable_phase_timers(true);
  spdlog::info("relaxing ({}, {}), alpha {}, e {}: {} particles, {} steps",
               options.scene.shape.cells_x, options.scene.shape.rows, options.scene.shape.alpha,
               options.scene.restitution, simulation.particles().size(), options.relaxation_steps);
  simulation.start_relaxation();
  simulation.advance(options.relaxation_steps);
  if (simulation.failure()) {
    spdlog::error("relaxation failed at step {}: {}", simulation.failure()->step,
                  simulation.failure()->reason);
    return internal_error;
  }
  spdlog::info("shearing at rate {} /s with mu_p = {}: {} steps", options.shear.shear_rate,
               options.shear.friction, options.shear_steps);
  simulation.start_shear(options.shear);
  if (options.energy_balance) simulation.enable_energy_balance(true);
  RecordedSeries series;
  simulation.advance(options.shear_steps, options.record_interval,
                     [&](const kernel::Observables& o) { series.append(o); });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
  write_output(options, simulation, series);
  if (options.energy_balance) print_energy_balance(simulation.energy_balance());
  if (options.profile) print_phase_times(simulation.phase_timers());
  if (simulation.failure()) {
    spdlog::error("shear failed at step {}: {}", simulation.failure()->step,
                  simulation.failure()->reason);
    return internal_error;
  }
  const double particle_steps = static_cast<double>(simulation.particles().size()) *
                                static_cast<double>(options.relaxation_steps + options.shear_steps);
  spdlog::info("{:.3g} particle-steps in {:.1f} s: {:.3g} particle-steps/s", particle_steps,
               seconds, particle_steps / seconds);
  if (series.size() < 2) {
    spdlog::warn("fewer than 2 records: no steady stress ratio (record_interval {})",
                 options.record_interval);
    return done;
  }
  const stats::SteadyValue stress_ratio = stats::steady_bulk_friction(
      column(series, "sigma_xy"), column(series, "sigma_yy"), options.steady_fraction);
  const stats::SteadyValue normal_stress =
      stats::steady_value(column(series, "sigma_yy"), options.steady_fraction);
  fmt::print("stress ratio mu_b = {:.5g} +- {:.2g}{} (final {:.0f}% of {} records)\n",
             stress_ratio.mean, stress_ratio.error,
             stress_ratio.reliable ? "" : " (series too short for a reliable error)",
             100 * options.steady_fraction, series.size());
  fmt::print("normal stress sigma_yy = {:.6g} +- {:.2g} Pa\n", normal_stress.mean,
             normal_stress.error);
  fmt::print("time series written to {}\n", options.output);
  return done;
}

}  // namespace

void add_simulate_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* command = app.add_subcommand(
      "simulate", "One relaxation and one shear run of the bicrystal (no MPI, no campaign).");
  kernel::Scene& scene = options->scene;
  command->add_option("--cells-x", scene.shape.cells_x, "N_x, columns of the lower half")
      ->check(in_range(kernel::parameter::cells_x))
      ->capture_default_str();
  command->add_option("--rows", scene.shape.rows, "N_y, mobile rows (even)")
      ->check(in_range(kernel::parameter::rows))
      ->capture_default_str();
  command->add_option("--alpha", scene.shape.alpha, "overlap of neighbours in units of d")
      ->check(in_range(kernel::parameter::alpha))
      ->capture_default_str();
  command->add_option("--restitution,-e", scene.restitution, "nominal restitution e (tsuji)")
      ->check(in_range(kernel::parameter::restitution))
      ->capture_default_str();
  command->add_option("--friction,--mu-p", options->shear.friction, "particle friction mu_p")
      ->check(in_range(kernel::parameter::friction))
      ->capture_default_str();
  command->add_option("--shear-rate", options->shear.shear_rate, "shear rate [1/s]")
      ->check(in_range(kernel::parameter::shear_rate))
      ->capture_default_str();
  command->add_option("--time-step,--dt", scene.time_step, "time step [s]")
      ->check(in_range(kernel::parameter::time_step))
      ->capture_default_str();
  command->add_option("--relaxation-steps", options->relaxation_steps)
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_option("--shear-steps", options->shear_steps)
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  command->add_option("--record-interval", options->record_interval, "steps between records")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command
      ->add_option("--steady-fraction", options->steady_fraction,
                   "final fraction of the series averaged for mu_b")
      ->check(CLI::Range(0.01, 1.0))
      ->capture_default_str();
  command->add_flag("--allow-unstable-time-step", options->allow_unstable_time_step,
                    "accept a time step above the stability bound (the blow-up detector still "
                    "watches the run)");
  command->add_flag("--energy-balance", options->energy_balance,
                    "measure the energy balance of the shear run (wall work, kinetic and elastic "
                    "energy changes, dissipation; costs extra time) and print it at the end");
  command->add_flag("--profile", options->profile,
                    "time the phases of the step (kick and drift, wall, neighbours, forces, "
                    "energy balance, measure) and print the time and share of each at the end");
  command->add_option("--output,-o", options->output, "HDF5 file for the time series")
      ->capture_default_str();
  command->callback([options, &exit_code] {
    try {
      exit_code = simulate(*options);
    } catch (const std::invalid_argument& error) {
      spdlog::error("{}", error.what());
      exit_code = bad_input;
    }
  });
}

}  // namespace orowan::app
