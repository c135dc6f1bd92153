#include "engine/campaign/kernel_speed_calibration.hpp"

#include <ctime>

#include "kernel/simulation.hpp"

namespace orowan::engine {
namespace {

// CPU time of this thread [s]: core-seconds, unaffected by other processes sharing the core.
double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// particle-steps per core-second of `steps` steps of the current phase.
double timed_speed(kernel::Simulation& simulation, long steps, long record_interval) {
  const double start = thread_cpu_seconds();
  simulation.advance(steps, record_interval);
  const double elapsed = thread_cpu_seconds() - start;
  return static_cast<double>(simulation.particles().size()) * static_cast<double>(steps) / elapsed;
}

}  // namespace

KernelSpeed measure_kernel_speed(const CalibrationSettings& settings) {
  kernel::Simulation simulation(settings.scene);
  simulation.start_relaxation();
  simulation.advance(settings.relaxation_steps, settings.record_interval);
  KernelSpeed speed;
  simulation.start_shear({.shear_rate = settings.shear_rate, .friction = 0.0});
  speed.frictionless = timed_speed(simulation, settings.timed_steps, settings.record_interval);
  simulation.start_shear({.shear_rate = settings.shear_rate, .friction = settings.friction});
  speed.frictional = timed_speed(simulation, settings.timed_steps, settings.record_interval);
  return speed;
}

}  // namespace orowan::engine
