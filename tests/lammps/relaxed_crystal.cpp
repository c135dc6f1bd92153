#include "relaxed_crystal.hpp"

namespace orowan::testing {

const kernel::Simulation& relaxed_crystal() {
  static const kernel::Simulation relaxed = [] {
    kernel::Simulation simulation{kernel::Scene{}};
    simulation.start_relaxation();
    simulation.advance(cross_check_relaxation_steps);
    return simulation;
  }();
  return relaxed;
}

}  // namespace orowan::testing
