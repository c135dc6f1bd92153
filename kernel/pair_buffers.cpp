#include "pair_buffers.hpp"

namespace orowan::kernel {

void size_pair_buffers(const PairLoopShape& shape, const NeighborList& list,
                       std::size_t particle_count, PairScratch& scratch, ContactForceSplit* split) {
  const std::size_t pair_count = list.size();
  scratch.fx.resize(pair_count);
  scratch.fy.resize(pair_count);
  if (shape.rotation) scratch.torque.resize(pair_count);
  if (shape.history) scratch.columns.resize(shape.column_count * stage_block);
  if (shape.record) {
    scratch.dx.resize(pair_count);
    scratch.dy.resize(pair_count);
  }
  if (shape.record || shape.energy) scratch.overlap.resize(pair_count);
  if (!shape.energy) return;
  for (auto* part : {&scratch.elastic_x, &scratch.elastic_y, &scratch.damping_x, &scratch.damping_y,
                     &scratch.elastic_energy}) {
    part->resize(pair_count);
  }
  if (split == nullptr) return;
  for (auto* part : {&split->hertz_x, &split->hertz_y, &split->damping_x, &split->damping_y}) {
    part->resize(particle_count);
  }
  // Without history there is no tangential part: empty, as the energy balance expects.
  for (auto* part : {&split->tangential_x, &split->tangential_y, &split->tangential_torque}) {
    part->resize(shape.history ? particle_count : 0);
  }
}

}  // namespace orowan::kernel
