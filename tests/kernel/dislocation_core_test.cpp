// Cluster finding of the dislocation core (kernel/dislocation_core.hpp) on constructed
// configurations, and the unwrapping of its x across the period.
//
// The lattice: a perfect triangular crystal of 40 columns x 12 mobile rows between two wall
// rows (spacing b = 0.95 d, periodic in x), whose contact numbers the tests set by hand, so the
// expected clusters are known exactly:
//  - a perfect crystal (every mobile Z = 6): no defect, no dislocation, core_size 0;
//  - one compact group of 8 defect particles: one dislocation of size 8 centred on the group;
//  - two separated groups (8 and 7): two dislocations, the core is the larger;
//  - a group straddling x = 0: one cluster, its centre within the group (exact circular mean);
//  - a lone rattler (Z = 4) and its two neighbours (Z = 5): a cluster of 3 < the minimum
//    dislocation size 6, so no dislocation.
// Centres are compared with the closed-form mean of the chosen particles to 1e-12 b.

#include "kernel/dislocation_core.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace orowan::kernel::test {
namespace {

constexpr double diameter = 1e-3;
constexpr double spacing = 0.95 * diameter;  // b
constexpr int columns = 40, mobile_rows = 12;

struct Lattice {
  Particles particles;
  Box box;
  NeighborList list;
  std::vector<int> contacts;

  Lattice() {
    const double row = std::sqrt(3.0) * spacing / 2.0;
    const auto add_row = [&](int k) {
      for (int i = 0; i < columns; ++i)
        particles.push_back(std::fmod((i + 0.5 * (k % 2)) * spacing, columns * spacing), k * row);
    };
    add_row(0);
    particles.mobile_begin = particles.size();
    for (int k = 1; k <= mobile_rows; ++k) add_row(k);
    particles.mobile_end = particles.size();
    add_row(mobile_rows + 1);
    box = {columns * spacing, (mobile_rows + 1) * row, diameter};
    list.skin = 0.5 * diameter;
    list.cutoff = diameter + list.skin;
    list.build(particles, box);
    contacts.assign(particles.size(), 6);
  }
  // Index of the mobile particle in column i of mobile row k (1-based rows).
  std::size_t at(int i, int k) const {
    return particles.mobile_begin + static_cast<std::size_t>((k - 1) * columns + i);
  }
  CoreSample find() {
    DislocationFinder finder;
    finder.link_distance = core_link_distance_over_b * spacing;
    return finder.find(particles, box, list, contacts);
  }
  // Mean x of particles given as offsets from a reference position (periodic).
  double mean_x(const std::vector<std::size_t>& members) const {
    const double reference = particles.x[members.front()];
    double sum = 0.0;
    for (const std::size_t i : members) {
      double dx = particles.x[i] - reference;
      dx -= box.length * std::round(dx / box.length);
      sum += dx;
    }
    double x = reference + sum / static_cast<double>(members.size());
    return x - box.length * std::floor(x / box.length);
  }
};

// A compact group around column i0 of rows 6 and 7: 4 + 4 neighbours.
std::vector<std::size_t> group_of_eight(const Lattice& lattice, int i0) {
  std::vector<std::size_t> members;
  for (int k = 6; k <= 7; ++k)
    for (int i = i0; i < i0 + 4; ++i) members.push_back(lattice.at((i + columns) % columns, k));
  return members;
}

TEST(DislocationCore, PerfectCrystalHasNoDefect) {
  Lattice lattice;
  const CoreSample sample = lattice.find();
  EXPECT_EQ(sample.defect_particles, 0);
  EXPECT_EQ(sample.dislocation_count, 0);
  EXPECT_EQ(sample.core_size, 0);
}

TEST(DislocationCore, OneCompactGroupIsOneDislocation) {
  Lattice lattice;
  const auto members = group_of_eight(lattice, 10);
  for (const std::size_t i : members) lattice.contacts[i] = 5;
  const CoreSample sample = lattice.find();
  EXPECT_EQ(sample.dislocation_count, 1);
  EXPECT_EQ(sample.core_size, 8);
  EXPECT_NEAR(sample.core_x, lattice.mean_x(members), 1e-12 * spacing);
  EXPECT_NEAR(sample.core_y, 6.5 * std::sqrt(3.0) * spacing / 2.0, 1e-12 * spacing);
}

TEST(DislocationCore, TwoSeparatedGroupsAreTwoDislocations) {
  Lattice lattice;
  const auto first = group_of_eight(lattice, 5);
  auto second = group_of_eight(lattice, 25);
  second.pop_back();  // 7 particles
  for (const std::size_t i : first) lattice.contacts[i] = 5;
  for (const std::size_t i : second) lattice.contacts[i] = 7;
  const CoreSample sample = lattice.find();
  EXPECT_EQ(sample.defect_particles, 15);
  EXPECT_EQ(sample.dislocation_count, 2);
  EXPECT_EQ(sample.core_size, 8);  // the larger one is the core
  EXPECT_NEAR(sample.core_x, lattice.mean_x(first), 1e-12 * spacing);
}

TEST(DislocationCore, GroupAcrossThePeriodicBoundaryIsOneCluster) {
  Lattice lattice;
  const auto members = group_of_eight(lattice, columns - 2);  // columns 38, 39, 0, 1
  for (const std::size_t i : members) lattice.contacts[i] = 5;
  const CoreSample sample = lattice.find();
  EXPECT_EQ(sample.dislocation_count, 1);
  EXPECT_EQ(sample.core_size, 8);
  // The centre lies at the boundary (within half a spacing of x = 0 or x = L), not at L/2,
  // where a plain mean of the wrapped x would put it.
  const double distance_to_boundary = std::min(sample.core_x, lattice.box.length - sample.core_x);
  EXPECT_LT(distance_to_boundary, spacing);
  const double expected = lattice.mean_x(members);
  double difference = sample.core_x - expected;
  difference -= lattice.box.length * std::round(difference / lattice.box.length);
  EXPECT_NEAR(difference, 0.0, 1e-12 * spacing);
}

TEST(DislocationCore, LoneRattlerIsNoDislocation) {
  Lattice lattice;
  lattice.contacts[lattice.at(20, 6)] = 4;
  lattice.contacts[lattice.at(19, 6)] = 5;
  lattice.contacts[lattice.at(21, 6)] = 5;
  const CoreSample sample = lattice.find();
  EXPECT_EQ(sample.defect_particles, 3);
  EXPECT_EQ(sample.core_size, 3);
  EXPECT_EQ(sample.dislocation_count, 0);
}

TEST(DislocationCore, WallParticlesAreNeverDefects) {
  Lattice lattice;
  for (std::size_t i = 0; i < lattice.particles.mobile_begin; ++i) lattice.contacts[i] = 3;
  EXPECT_EQ(lattice.find().defect_particles, 0);
}

// A core carried around the box several times: sampled every L/7 (below L/2), the unwrapped
// x is continuous and monotonic and ends at the total distance travelled, 5 L + 0.3 L.
TEST(CoreTracker, UnwrapsACoreCarriedAroundTheBox) {
  const double length = 1.0;
  CoreTracker tracker;
  const int samples = 37;  // 36 steps of (5.3 / 36) L each
  const double step = 5.3 * length / (samples - 1);
  double previous = -1.0;
  double unwrapped = 0.0;
  for (int k = 0; k < samples; ++k) {
    const double travelled = 0.2 + k * step;
    unwrapped = tracker.follow(std::fmod(travelled, length), length);
    EXPECT_GT(unwrapped, previous);
    if (k > 0) {
      EXPECT_NEAR(unwrapped - previous, step, 1e-12);
    }
    previous = unwrapped;
  }
  EXPECT_NEAR(unwrapped - 0.2, 5.3 * length, 1e-12);
}

// Gliding backwards works alike.
TEST(CoreTracker, UnwrapsBackwardGlide) {
  CoreTracker tracker;
  double x = 0.0;
  for (int k = 0; k < 50; ++k) x = tracker.follow(std::fmod(10.0 - 0.15 * k, 1.0), 1.0);
  EXPECT_NEAR(x - std::fmod(10.0, 1.0), -0.15 * 49, 1e-9);
}

}  // namespace
}  // namespace orowan::kernel::test
