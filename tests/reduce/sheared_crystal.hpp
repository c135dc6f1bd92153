#pragma once
// A short real shear run of the kernel turned into what the reducer reads from a store: the run
// table's parameters (ShearRun) and the recorded series (store/recorded_series.hpp), through the
// engine's own run driver (engine/farm/run_driver.hpp) and mapping of kernel observables to store
// columns.

#include <string_view>

#include "engine/campaign/dislocation_speeds.hpp"
#include "engine/farm/run_driver.hpp"
#include "kernel/bicrystal.hpp"
#include "kernel/simulation.hpp"
#include "reduce/shear_run.hpp"

namespace orowan::reduce::test {

struct ShearedCrystal {
  ShearRun run;
  RecordedSeries series;
  bool failed = false;
};

// Relaxes `scene` for `relaxation_steps`, shears it for `shear_steps` recording every
// `record_interval`.
inline ShearedCrystal shear_crystal(const kernel::Scene& scene, kernel::ShearSettings shear,
                                    long relaxation_steps, long shear_steps, long record_interval) {
  kernel::Simulation simulation(scene);
  simulation.start_relaxation();
  simulation.advance(relaxation_steps);
  simulation.start_shear(shear);
  ShearedCrystal result;
  engine::drive_run(simulation, engine::recording_only(shear_steps, record_interval),
                    &result.series);
  result.failed = simulation.failure().has_value();
  const kernel::BicrystalGeometry geometry =
      kernel::bicrystal_geometry(scene.shape, scene.material);
  ShearRun& run = result.run;
  run.cells_x = scene.shape.cells_x;
  run.rows = scene.shape.rows;
  run.alpha = scene.shape.alpha;
  run.shear_rate = shear.shear_rate;
  run.friction = shear.friction;
  run.restitution = scene.restitution;
  run.lattice_spacing = geometry.lattice_spacing;
  run.dislocation_speed = engine::dislocation_speed(geometry, shear.shear_rate);
  run.sound_speed = engine::sound_speed(scene.material, scene.shape.alpha);
  run.mobile_count = static_cast<long>(geometry.mobile_count);
  run.time_step = scene.time_step;
  run.length = geometry.box.length;
  run.height = geometry.box.height;
  run.depth = scene.material.diameter;
  return result;
}

}  // namespace orowan::reduce::test
