#include "block_average.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace orowan::stats {

namespace {

double mean_of(const std::vector<double>& values) {
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

BlockingLevel level_of(const std::vector<double>& blocks, std::size_t block_size) {
  const double mean = mean_of(blocks);
  double sum_of_squares = 0.0;
  for (const double value : blocks) sum_of_squares += (value - mean) * (value - mean);
  const double n = static_cast<double>(blocks.size());
  const double c0 = sum_of_squares / n;
  BlockingLevel level;
  level.block_size = block_size;
  level.block_count = blocks.size();
  level.standard_error = std::sqrt(c0 / (n - 1.0));
  level.error_of_error = level.standard_error / std::sqrt(2.0 * (n - 1.0));
  return level;
}

// One blocking transformation: x'_i = (x_{2i} + x_{2i+1}) / 2; an odd last sample is dropped.
std::vector<double> halve(const std::vector<double>& values) {
  std::vector<double> blocks(values.size() / 2);
  for (std::size_t i = 0; i < blocks.size(); ++i)
    blocks[i] = 0.5 * (values[2 * i] + values[2 * i + 1]);
  return blocks;
}

}  // namespace

BlockAverage block_average(std::span<const double> samples, const BlockingSettings& settings) {
  if (samples.size() < 2)
    throw std::invalid_argument("block_average: need at least 2 samples, got " +
                                std::to_string(samples.size()));
  if (!std::all_of(samples.begin(), samples.end(), [](double x) { return std::isfinite(x); }))
    throw std::invalid_argument("block_average: the series holds a non-finite value");

  BlockAverage result;
  result.sample_count = samples.size();
  std::vector<double> blocks(samples.begin(), samples.end());
  result.mean = mean_of(blocks);
  for (std::size_t block_size = 1; blocks.size() >= 2; block_size *= 2) {
    result.levels.push_back(level_of(blocks, block_size));
    blocks = halve(blocks);
  }

  const double n = static_cast<double>(samples.size());
  const double first_error = result.levels.front().standard_error;
  const BlockingLevel* chosen = nullptr;
  for (const BlockingLevel& level : result.levels) {
    const double ratio = first_error > 0.0 ? level.standard_error / first_error : 1.0;
    const double block = static_cast<double>(level.block_size);
    if (block * block * block > 2.0 * n * std::pow(ratio, 4)) {
      chosen = &level;
      break;
    }
  }
  result.reliable = chosen != nullptr && chosen->block_count >= settings.minimum_blocks;
  if (!result.reliable) {
    // Largest estimate over the levels with at least 4 blocks (2-block levels are too noisy
    // to take a maximum over), or over all levels if the series is shorter than that.
    const std::size_t fewest = result.levels.front().block_count >= 4 ? 4 : 2;
    chosen = &result.levels.front();
    for (const BlockingLevel& level : result.levels)
      if (level.block_count >= fewest && level.standard_error > chosen->standard_error)
        chosen = &level;
  }
  result.standard_error = chosen->standard_error;
  result.error_of_error = chosen->error_of_error;
  result.block_size = chosen->block_size;
  result.block_count = chosen->block_count;
  return result;
}

}  // namespace orowan::stats
