#pragma once
// A small campaign written out for the engine's unit tests: 1 size, 1 alpha, 2 restitutions
// (2 relaxations) x 2 shear rates x 2 frictions (8 shear runs); `rates` replaces the rates,
// `protocol_extra` adds keys to the protocol map (e.g. ", snapshot_interval: 150").

#include <string>

namespace orowan::engine::testing {

inline std::string tiny_campaign_yaml(const std::string& rates = "[1, 3]",
                                      const std::string& protocol_extra = "") {
  return R"(name: engine_unit
store: engine_unit.h5
material: {density: 1000, diameter: 1.0e-3, youngs_modulus: 1.0e6, poisson_ratio: 0.45}
time_step: 8.9e-6
protocol: {relaxation_steps: 700, shear_steps: 900, record_interval: 50, checkpoint_interval: 300)" +
         protocol_extra + R"(}
grid:
  sizes: [[8, 4]]
  alpha: [0.05]
  shear_rate: )" +
         rates + R"(
  friction: [0, 0.1]
  restitution: [0.4, 0.8]
)";
}

}  // namespace orowan::engine::testing
