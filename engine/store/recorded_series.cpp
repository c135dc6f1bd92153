#include "engine/store/recorded_series.hpp"

namespace orowan::engine {

std::array<double, observable_count> observable_values(const kernel::Observables& o) {
  return {static_cast<double>(o.step),
          o.strain,
          o.sigma_xx,
          o.sigma_yy,
          o.sigma_xy,
          o.sigma_yx,
          o.coordination,
          o.coordination_deficit,
          o.kinetic_energy,
          o.elastic_energy,
          o.wall_force_x,
          o.wall_force_y,
          o.wall_displacement,
          o.max_overlap,
          o.rotational_kinetic_energy,
          o.dislocation_count,
          o.core_size,
          o.core_x,
          o.core_y};
}

}  // namespace orowan::engine
