#pragma once
// A short real shear run of the kernel turned into what the reducer reads from a store: the run
// table's parameters (ShearRun) and the recorded series (ShearSeries), through the engine's own
// mapping of kernel observables to store columns (engine/store/recorded_series.hpp).

#include <string_view>

#include "engine/campaign/dislocation_speeds.hpp"
#include "engine/store/recorded_series.hpp"
#include "kernel/bicrystal.hpp"
#include "kernel/simulation.hpp"
#include "reduce/shear_run.hpp"

namespace orowan::reduce::test {

struct ShearedCrystal {
  ShearRun run;
  ShearSeries series;
  bool failed = false;
};

inline const std::vector<double>& column(const engine::RecordedSeries& recorded,
                                         std::string_view name) {
  for (std::size_t k = 0; k < engine::observable_count; ++k)
    if (store_layout::observables[k] == name) return recorded.columns[k];
  throw std::logic_error("no observable " + std::string(name));
}

// Relaxes `scene` for `relaxation_steps`, shears it for `shear_steps` recording every
// `record_interval`.
inline ShearedCrystal shear_crystal(const kernel::Scene& scene, kernel::ShearSettings shear,
                                    long relaxation_steps, long shear_steps, long record_interval) {
  kernel::Simulation simulation(scene);
  simulation.start_relaxation();
  simulation.advance(relaxation_steps);
  simulation.start_shear(shear);
  engine::RecordedSeries recorded;
  simulation.advance(shear_steps, record_interval,
                     [&](const kernel::Observables& o) { recorded.append(o); });
  ShearedCrystal result;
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
  ShearSeries& s = result.series;
  s.strain = column(recorded, "strain");
  s.sigma_xx = column(recorded, "sigma_xx");
  s.sigma_yy = column(recorded, "sigma_yy");
  s.sigma_xy = column(recorded, "sigma_xy");
  s.sigma_yx = column(recorded, "sigma_yx");
  s.coordination_deficit = column(recorded, "coordination_deficit");
  s.wall_force_x = column(recorded, "wall_force_x");
  s.kinetic_energy = column(recorded, "kinetic_energy");
  s.rotational_kinetic_energy = column(recorded, "rotational_kinetic_energy");
  s.dislocation_count = column(recorded, "dislocation_count");
  s.core_x = column(recorded, "core_x");
  return result;
}

}  // namespace orowan::reduce::test
