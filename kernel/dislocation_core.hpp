#pragma once
// The defects of the sheared triangular crystal and the dislocation core among them.
//
// A perfect compressed triangular crystal gives every mobile particle Z = 6 contacts (the walls
// count). Around an edge dislocation the dilated side of the core is stretched past the
// pre-compression alpha d and contacts open, so the particles with Z != 6 mark the core
// (tests/kernel/dislocation_test.cpp). Definitions:
//  - defect particle: a mobile particle whose contact number differs from 6;
//  - link: two defect particles closer than link_distance = 1.5 b (b = (1 - alpha) d; nearest
//    neighbours sit at ~b, the next shell at sqrt(3) b), periodic in x. Links are looked for
//    among the pairs of the Verlet list (cutoff d + skin = 1.5 d >= 1.5 b when it was built),
//    so finding them costs one pass over the pairs and no search;
//  - cluster: a connected component of defect particles over the links;
//  - dislocation: a cluster of at least min_dislocation_size particles. A rattler (one particle
//    with too few contacts) makes a cluster of itself and the two or three neighbours it no
//    longer touches; a core makes ~10 (N(6-Z) ~ 15 on the relaxed (100,40) crystal). The
//    default 6 separates the two: measured on the demo campaign's scenes (docs/reduce.md).
//  - the core: the largest cluster (ties: the one holding the lowest particle index); its
//    centre is the circular mean of x over the period L (order-free and exact across the
//    periodic boundary) and the mean of y.

#include <cstdint>
#include <vector>

#include "box.hpp"
#include "neighbor_list.hpp"
#include "particles.hpp"

namespace orowan::kernel {

inline constexpr int default_min_dislocation_size = 6;
inline constexpr double core_link_distance_over_b = 1.5;

struct CoreSample {
  int defect_particles = 0;   // mobile particles with Z != 6
  int dislocation_count = 0;  // clusters of >= min_dislocation_size particles
  int core_size = 0;          // particles in the largest cluster (0: no defect at all)
  double core_x = 0.0;        // centre of the largest cluster, wrapped into [0, L) [m]
  double core_y = 0.0;        // [m]
};

struct DislocationFinder {
  double link_distance = 0.0;  // [m]
  int min_dislocation_size = default_min_dislocation_size;

  // Clusters the defects of `contacts` (contact numbers of every particle, walls included).
  CoreSample find(const Particles& particles, const Box& box, const NeighborList& list,
                  const std::vector<int>& contacts);

 private:
  std::vector<std::int32_t> parent_;  // union-find over particle indices (scratch)
  std::vector<std::int32_t> size_;
};

// Follows the core's x across the periodic boundary so that it is continuous in time: between
// two samples the core is taken to have moved by the minimum image of the change of its wrapped
// x. That is exact while it moves less than L/2 between samples, which the kernel guarantees by
// sampling often enough (Simulation, core_sampling_interval).
struct CoreTracker {
  bool has_previous = false;
  double previous_wrapped_x = 0.0;  // [m]
  double unwrapped_x = 0.0;         // [m]

  // The unwrapped x of a core now at `wrapped_x`.
  double follow(double wrapped_x, double length);
};

}  // namespace orowan::kernel
