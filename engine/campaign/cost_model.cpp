#include "engine/campaign/cost_model.hpp"

#include "engine/campaign/run_plan.hpp"
#include "kernel/bicrystal.hpp"

namespace orowan::engine {

std::size_t particle_count(const kernel::BicrystalShape& shape, const kernel::Material& material) {
  const kernel::BicrystalGeometry geometry = kernel::bicrystal_geometry(shape, material);
  return geometry.mobile_count + geometry.bottom_wall_count + geometry.top_wall_count;
}

KernelSpeed calibrated_kernel_speed(kernel::KernelPath path) {
  return path == kernel::KernelPath::avx512 ? avx512_kernel_speed : baseline_kernel_speed;
}

double core_seconds(double particles, double steps, bool frictional, const KernelSpeed& speed) {
  return particles * steps / (frictional ? speed.frictional : speed.frictionless);
}

bool is_frictional(const PlannedRun& run) {
  return run.kind == RunKind::shear && run.shear.friction > 0.0;
}

double particle_steps(const PlannedRun& run) {
  return static_cast<double>(particle_count(run.scene.shape, run.scene.material)) *
         static_cast<double>(run.steps);
}

double estimated_core_seconds(const PlannedRun& run, const KernelSpeed& speed) {
  return core_seconds(static_cast<double>(particle_count(run.scene.shape, run.scene.material)),
                      static_cast<double>(run.steps), is_frictional(run), speed);
}

}  // namespace orowan::engine
