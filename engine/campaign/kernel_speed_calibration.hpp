#pragma once
// Measures the kernel speeds the cost model needs (see cost_model.hpp, "Recalibrating").
//
// One Simulation of the bicrystal is relaxed briefly (so that contacts and neighbour-list
// rebuilds are those of a sheared crystal, not of the perfect start lattice), then sheared
// for `timed_steps` steps with mu_p = 0 and again with mu_p = `friction`; each phase is
// timed by the CPU time of the calling thread (core-seconds, what the cost model predicts; other
// processes sharing the core do not count, though they still compete for caches).

#include "engine/campaign/cost_model.hpp"
#include "kernel/scene.hpp"

namespace orowan::engine {

struct CalibrationSettings {
  kernel::Scene scene;  // default: (100,40), alpha 0.05, e 0.4, dt 8.9e-6 s
  long relaxation_steps = 20000;
  long timed_steps = 5000;  // per law
  long record_interval = 1000;
  double shear_rate = 1.0;  // [1/s]
  double friction = 0.1;    // mu_p of the frictional phase
};

KernelSpeed measure_kernel_speed(const CalibrationSettings& settings = {});

}  // namespace orowan::engine
