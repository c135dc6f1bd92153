#pragma once
// Mean of a correlated series and its standard error by block averaging.
//
// Flyvbjerg & Petersen, J. Chem. Phys. 91, 461 (1989): the series is repeatedly halved by
// averaging neighbouring pairs (blocking transformation). At level k, with n_k blocks of
// 2^k samples, the variance of the mean is estimated as c0_k / (n_k - 1), c0_k the (biased)
// variance of the block values; this estimate rises with k while the blocks are shorter than
// the correlation time and levels off into a plateau once they are longer. Its own relative
// error is 1 / sqrt(2 (n_k - 1)).
//
// The plateau level is chosen by the criterion of Lee, Kennedy et al., Phys. Rev. E 83,
// 066706 (2011) (as in the `pyblock` package): the smallest block size B = 2^k with
//   B^3 > 2 n (SE_k / SE_0)^4,
// where (SE_k/SE_0)^2 estimates 2 tau_int, so that the bias of order tau/B is smaller than the
// statistical error of order sqrt(B/n). When no level satisfies it, or the chosen level keeps
// fewer than `minimum_blocks` blocks, the series is too short for a reliable error: the error
// reported is then the largest estimate over the levels with at least 2 blocks (a lower bound
// of the true error in practice) and `reliable` is false.

#include <cstddef>
#include <span>
#include <vector>

namespace orowan::stats {

struct BlockingLevel {
  std::size_t block_size = 0;   // samples per block, 2^k
  std::size_t block_count = 0;  // n_k
  double standard_error = 0.0;  // sqrt(c0_k / (n_k - 1))
  double error_of_error = 0.0;  // standard_error / sqrt(2 (n_k - 1))
};

struct BlockAverage {
  double mean = 0.0;
  double standard_error = 0.0;  // of the mean, from the chosen level
  double error_of_error = 0.0;  // statistical uncertainty of standard_error
  std::size_t sample_count = 0;
  std::size_t block_size = 0;  // samples per block at the chosen level
  std::size_t block_count = 0;
  bool reliable = false;              // plateau criterion met with >= minimum_blocks blocks
  std::vector<BlockingLevel> levels;  // every level with at least 2 blocks, k = 0, 1, ...
};

struct BlockingSettings {
  // Fewest blocks at the chosen level for the error to count as reliable: with 8 blocks the
  // error itself is uncertain by 1/sqrt(14) = 27%.
  std::size_t minimum_blocks = 8;
};

// Mean and block-averaged standard error of `samples` (at least 2 values; every value finite).
// Throws std::invalid_argument otherwise.
BlockAverage block_average(std::span<const double> samples, const BlockingSettings& settings = {});

}  // namespace orowan::stats
