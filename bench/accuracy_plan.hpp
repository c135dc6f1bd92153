#pragma once
// What the speed-against-error report runs (README, "Speed against error") and what it costs.
//
// Scene: the reference bicrystal ((100,40), alpha 0.05, e 0.4; kernel/scene.hpp defaults) with
// the default time step dt_0 = 8.9e-6 s. Cases: shear rates 0.3 and 1 /s x mu_p 0 and 0.1.
//
// Relaxation: ONE, at the smallest time step (dt_0 / 2), shared by every shear run of every
// case and time step. The relaxed crystal is a mechanical equilibrium (forces balance, the
// particles at rest): which equilibrium is reached does not depend on dt beyond the path taken
// to it, and every dt integrates the same forces once it starts from it. Starting all runs from
// the identical state makes the differences between their steady values the time-step error of
// the shear dynamics alone (a relaxation per dt would add a different start, e.g. a different
// dislocation position, to each) and costs one relaxation instead of one per dt.
//
// Time steps: dt = m dt_0 for m = 0.5 (the reference of the comparison), 1, 1.5, 2, 3, then 4,
// 5, 6, ... until the run of a case fails (the kernel's blow-up detector), at most
// max_multiplier. Velocity Verlet on the pre-compressed lattice is linearly stable below
// t_c / 2.72 (kernel/stability.hpp), m ~ 5.6 here: the budget assumes the first m above that
// fails at once (a blow-up grows exponentially, within a few hundred steps). Frictional runs
// fail earlier (m = 4 in quick checks; bench/accuracy.md, "What to expect"), which the budget
// does not count on.
//
// Run length: each run shears to the same strain, so that every run holds the same number of
// dislocation passes. One pass slips the crystal by b, a strain of b/H = 0.028 at N_y = 40,
// whatever the rate (engine/campaign/dislocation_speeds.hpp: t_pass = b / (H shear_rate)).
// The default 1.5 of strain is ~53 passes per run and ~10.6 in the final 20% window that the
// steady values average (the start-up transient of mu_b lasts ~0.05 of strain, 2 passes, in
// quick checks); the run at dt_0 goes on to 3 (~106 passes) for the run-length study, its
// first 1.5 being its row of the time-step table. Steps per unit strain are 1/(rate dt): 3.7e5
// at rate 0.3 and dt_0, so the slow rate and the reference dt_0/2 dominate the cost: ~31 min
// on one core at 4e7 / 1.3e7 particle-steps/s (frictionless / frictional), the kernel's speeds
// when this report was designed; the budget printed up front uses the cost model's current
// calibration.
//
// Records: one every `record_strain` of strain at every rate and dt (the same sampling of the
// same physical series for all), 1000 per unit strain: 300 records in a 20% window of a
// sweep run, every 112 steps at rate 1 and dt_0, every 22 at rate 1 and 5 dt_0 (a recording
// step also sums the virial and contacts: a few per cent of the speed at the largest dt).
//
// --scale s multiplies the relaxation time, both strains and the record spacing (the number
// of records per run stays the same, so the statistics code sees series of full length).

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "engine/campaign/cost_model.hpp"
#include "kernel/bicrystal.hpp"
#include "kernel/scene.hpp"
#include "kernel/stability.hpp"

namespace orowan::bench {

struct ShearCase {
  double shear_rate = 1.0;  // [1/s]
  double friction = 0.0;    // mu_p
};

struct AccuracyPlan {
  kernel::Scene scene;  // the reference scene; scene.time_step is dt_0
  std::vector<ShearCase> cases = {{0.3, 0.0}, {0.3, 0.1}, {1.0, 0.0}, {1.0, 0.1}};
  std::vector<double> multipliers = {0.5, 1.0, 1.5, 2.0, 3.0};  // then + 1 until a run fails
  double max_multiplier = 12.0;
  double reference_multiplier = 0.5;  // the smallest: the relaxation's dt and the reference
  double default_multiplier = 1.0;    // dt_0: its run is extended for the run-length study
  double relaxation_time = 0.89;      // [s] at mu_p = 0 (the dislocation forms within ~0.1 s)
  double sweep_strain = 1.5;          // strain of every run of the time-step sweep
  double run_length_strain = 3.0;     // strain of the run at dt_0 (run-length study)
  double record_strain = 1e-3;        // strain between records
  double steady_fraction = 0.2;       // final window of the steady values
  double wide_fraction = 0.5;         // the alternative window of the run-length study
  int run_length_halvings = 5;        // run lengths L, L/2, ... L/2^halvings

  // The same plan with every length multiplied by `scale` (0 < scale <= 1 for a quick check).
  AccuracyPlan scaled(double scale) const {
    AccuracyPlan plan = *this;
    plan.relaxation_time *= scale;
    plan.sweep_strain *= scale;
    plan.run_length_strain *= scale;
    plan.record_strain *= scale;
    return plan;
  }

  double time_step(double multiplier) const { return multiplier * scene.time_step; }
  kernel::Scene scene_at(double multiplier) const {
    kernel::Scene at = scene;
    at.time_step = time_step(multiplier);
    return at;
  }
};

// Steps between records: the record spacing in strain at this rate and dt, at least 1.
inline long record_interval(const AccuracyPlan& plan, double shear_rate, double time_step) {
  return std::max(1L, std::lround(plan.record_strain / (shear_rate * time_step)));
}

// Steps that shear to at least `strain`, a whole number of record intervals (the last step is
// a recording step).
inline long shear_steps(const AccuracyPlan& plan, double shear_rate, double time_step,
                        double strain) {
  const long interval = record_interval(plan, shear_rate, time_step);
  const double records = std::ceil(strain / (shear_rate * time_step * interval) - 1e-9);
  return std::max(1L, static_cast<long>(records)) * interval;
}

inline long relaxation_steps(const AccuracyPlan& plan) {
  return std::max(1L,
                  std::lround(plan.relaxation_time / plan.time_step(plan.reference_multiplier)));
}

// Largest multiplier of dt_0 at which velocity Verlet is linearly stable on the crystal at its
// pre-compression, dt < 2 sqrt(m / (6 k_lin)) = t_c 2 / (pi sqrt(3)) (kernel/stability.hpp).
inline double linear_stability_multiplier(const AccuracyPlan& plan) {
  const double contact_time =
      kernel::lattice_contact_time(plan.scene.material, plan.scene.shape.alpha);
  return contact_time * 2.0 / (std::numbers::pi * std::sqrt(3.0)) / plan.scene.time_step;
}

// The multipliers a case runs if none fails first: the listed ones, then + 1 up to
// max_multiplier.
inline std::vector<double> sweep_multipliers(const AccuracyPlan& plan) {
  std::vector<double> all = plan.multipliers;
  for (double m = std::floor(all.back()) + 1.0; m <= plan.max_multiplier; m += 1.0)
    all.push_back(m);
  return all;
}

// One shear run of the budget.
struct PlannedShearRun {
  ShearCase shear_case;
  double multiplier = 1.0;
  double strain = 0.0;
  long steps = 0;
  double core_seconds = 0.0;  // estimated at the calibrated kernel speed
  bool extra_path = false;    // a run of another kernel path (accuracy_paths.hpp)
};

struct AccuracyBudget {
  long relaxation_steps = 0;
  double relaxation_core_seconds = 0.0;
  std::vector<PlannedShearRun> runs;  // runs expected to complete (below the linear bound)
  double total_core_seconds = 0.0;
};

// The runs of every case up to the linear stability bound (runs above it are expected to blow
// up within a few hundred steps and count as free), plus one run at dt_0 of the sweep strain
// for each of `extra_runs` (the other kernel paths; costed at the frictional speed, the slower
// one, since a path may not take the frictionless fast path), at the calibrated speeds of
// engine/campaign/cost_model.hpp.
inline AccuracyBudget accuracy_budget(
    const AccuracyPlan& plan, const std::vector<ShearCase>& extra_runs = {},
    const engine::KernelSpeed& speed = engine::calibrated_kernel_speed()) {
  const double particles =
      static_cast<double>(engine::particle_count(plan.scene.shape, plan.scene.material));
  AccuracyBudget budget;
  budget.relaxation_steps = relaxation_steps(plan);
  budget.relaxation_core_seconds = engine::core_seconds(
      particles, static_cast<double>(budget.relaxation_steps), /*frictional=*/false, speed);
  const double bound = linear_stability_multiplier(plan);
  const auto add = [&](const ShearCase& c, double multiplier, double strain, bool frictional,
                       bool extra_path) {
    PlannedShearRun run{c, multiplier, strain,
                        shear_steps(plan, c.shear_rate, plan.time_step(multiplier), strain)};
    run.extra_path = extra_path;
    run.core_seconds =
        engine::core_seconds(particles, static_cast<double>(run.steps), frictional, speed);
    budget.runs.push_back(run);
  };
  for (const ShearCase& c : plan.cases) {
    for (const double m : sweep_multipliers(plan)) {
      if (m > bound) break;
      add(c, m, m == plan.default_multiplier ? plan.run_length_strain : plan.sweep_strain,
          c.friction > 0.0, false);
    }
  }
  for (const ShearCase& c : extra_runs)
    add(c, plan.default_multiplier, plan.sweep_strain, /*frictional=*/true, /*extra_path=*/true);
  budget.total_core_seconds = budget.relaxation_core_seconds;
  for (const PlannedShearRun& run : budget.runs) budget.total_core_seconds += run.core_seconds;
  return budget;
}

}  // namespace orowan::bench
