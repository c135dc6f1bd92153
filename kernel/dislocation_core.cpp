#include "dislocation_core.hpp"

#include <cmath>
#include <numbers>

namespace orowan::kernel {
namespace {

std::int32_t root_of(std::vector<std::int32_t>& parent, std::int32_t i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];  // path halving
    i = parent[i];
  }
  return i;
}

}  // namespace

CoreSample DislocationFinder::find(const Particles& particles, const Box& box,
                                   const NeighborList& list, const std::vector<int>& contacts) {
  const std::size_t n = particles.size();
  parent_.resize(n);
  size_.assign(n, 0);
  CoreSample sample;
  for (std::size_t i = 0; i < n; ++i) {
    parent_[i] = static_cast<std::int32_t>(i);
    if (particles.is_mobile(i) && contacts[i] != 6) {
      size_[i] = 1;
      ++sample.defect_particles;
    }
  }
  if (sample.defect_particles == 0) return sample;

  const double link2 = link_distance * link_distance;
  for (std::size_t p = 0; p < list.size(); ++p) {
    const std::int32_t i = list.first[p], j = list.second[p];
    const bool i_defect = particles.is_mobile(i) && contacts[i] != 6;
    const bool j_defect = particles.is_mobile(j) && contacts[j] != 6;
    if (!i_defect || !j_defect) continue;
    const double dx = particles.x[i] - particles.x[j] - list.shift_x[p];
    const double dy = particles.y[i] - particles.y[j];
    if (dx * dx + dy * dy >= link2) continue;
    std::int32_t a = root_of(parent_, i), b = root_of(parent_, j);
    if (a == b) continue;
    if (b < a) std::swap(a, b);  // the root is the lowest index: ties resolve deterministically
    parent_[b] = a;
    size_[a] += size_[b];
    size_[b] = 0;
  }

  std::int32_t core_root = -1;
  for (std::size_t i = 0; i < n; ++i) {
    if (parent_[i] != static_cast<std::int32_t>(i) || size_[i] == 0) continue;
    if (size_[i] >= min_dislocation_size) ++sample.dislocation_count;
    if (core_root < 0 || size_[i] > size_[core_root]) core_root = static_cast<std::int32_t>(i);
  }
  sample.core_size = size_[core_root];

  // Circular mean of x over the period (Mardia): the centre is exact across the boundary.
  const double wave_number = 2.0 * std::numbers::pi / box.length;
  double sum_cos = 0.0, sum_sin = 0.0, sum_y = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!particles.is_mobile(i) || contacts[i] == 6) continue;
    if (root_of(parent_, static_cast<std::int32_t>(i)) != core_root) continue;
    sum_cos += std::cos(wave_number * particles.x[i]);
    sum_sin += std::sin(wave_number * particles.x[i]);
    sum_y += particles.y[i];
  }
  double x = std::atan2(sum_sin, sum_cos) / wave_number;
  if (x < 0.0) x += box.length;
  sample.core_x = x;
  sample.core_y = sum_y / sample.core_size;
  return sample;
}

double CoreTracker::follow(double wrapped_x, double length) {
  if (!has_previous) {
    unwrapped_x = wrapped_x;
  } else {
    double step = wrapped_x - previous_wrapped_x;
    step -= length * std::round(step / length);
    unwrapped_x += step;
  }
  has_previous = true;
  previous_wrapped_x = wrapped_x;
  return unwrapped_x;
}

}  // namespace orowan::kernel
