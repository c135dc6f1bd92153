#pragma once
// The divider floor of a contact law: the time its square roots and divisions alone take.
//
// A pair of a law costs at least  n_sqrt t_sqrt + n_div t_div  seconds, where n_sqrt and n_div
// are the law's correctly rounded square roots and divisions per pair (its
// `square_roots_per_pair` and `divisions_per_pair`) and t_sqrt, t_div the processor's
// reciprocal throughput per element of the vector instructions (VSQRTPD, VDIVPD). On x86 both
// run on one unit, the divider, which no other instruction uses and which does not overlap
// one of its operations with the next; measured here as one mixed stream in the law's
// proportions, so the figure includes whatever the two cost together. Then a step of a system
// of P particles and N pairs takes at least N (n_sqrt t_sqrt + n_div t_div), and no kernel that
// keeps the law's IEEE operations runs faster than
//   P / (N (n_sqrt t_sqrt + n_div t_div))  particle-steps/s.
// Everything else of the step (the other arithmetic, memory, the force sums, the integration)
// only adds to it.
//
// Measured on operands like the kernel's (squared distances near d^2, overlaps of 1e-6 d to
// 1e-2 d): the divider's time depends on the operand on some processors. The widest vector of
// the processor is tried and the narrower one, and the faster counts: a floor must not depend on
// which width a compiler picks.

#include <immintrin.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

namespace orowan::bench {

struct DividerMix {
  int square_roots = 0;  // per pair
  int divisions = 0;     // per pair
};

namespace divider_floor_detail {

// One pass of the mix over `count` elements (a multiple of 8) of `operands`, 8 elements (one
// AVX-512 vector or two AVX2 vectors) at a time; the results go to `sink` so that nothing is
// optimised away. The operations of one element are independent of the next element's.
template <int Width>
struct Lanes;

template <>
struct Lanes<4> {
  __attribute__((target("avx2"))) static void pass(const DividerMix mix, const double* operands,
                                                   std::size_t count, double* sink) {
    __m256d total = _mm256_setzero_pd();
    for (std::size_t i = 0; i < count; i += 4) {
      __m256d x = _mm256_loadu_pd(operands + i);
      for (int k = 0; k < mix.square_roots; ++k) {
        asm volatile("" : "+v"(x));  // a new operand for the compiler: no common subexpression
        total = _mm256_add_pd(total, _mm256_sqrt_pd(x));
      }
      for (int k = 0; k < mix.divisions; ++k) {
        asm volatile("" : "+v"(x));
        total = _mm256_add_pd(total, _mm256_div_pd(_mm256_set1_pd(1.0), x));
      }
    }
    _mm256_storeu_pd(sink, total);
  }
};

template <>
struct Lanes<8> {
  __attribute__((target("avx512f"))) static void pass(const DividerMix mix, const double* operands,
                                                      std::size_t count, double* sink) {
    __m512d total = _mm512_setzero_pd();
    for (std::size_t i = 0; i < count; i += 8) {
      __m512d x = _mm512_loadu_pd(operands + i);
      for (int k = 0; k < mix.square_roots; ++k) {
        asm volatile("" : "+v"(x));  // a new operand for the compiler: no common subexpression
        // (The masked form: the plain one trips a false -Wmaybe-uninitialized in GCC 12's header.)
        total = _mm512_add_pd(total, _mm512_maskz_sqrt_pd(0xFF, x));
      }
      for (int k = 0; k < mix.divisions; ++k) {
        asm volatile("" : "+v"(x));
        total = _mm512_add_pd(total, _mm512_div_pd(_mm512_set1_pd(1.0), x));
      }
    }
    _mm512_storeu_pd(sink, total);
  }
};

// Seconds per element of `mix` at width `Width`: the fastest of `repeats` timings of many passes.
template <int Width>
double seconds_per_element(const DividerMix mix, const std::vector<double>& operands, int repeats) {
  constexpr int passes = 2000;
  double sink[8] = {};
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    for (int p = 0; p < passes; ++p) {
      Lanes<Width>::pass(mix, operands.data(), operands.size(), sink);
      asm volatile("" : : "r"(sink) : "memory");
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    best = std::min(best, seconds / (static_cast<double>(passes) * operands.size()));
  }
  return best;
}

}  // namespace divider_floor_detail

// Seconds per pair that `mix` takes on this processor's divider (see the header comment).
inline double divider_seconds_per_pair(const DividerMix mix, double diameter, int repeats = 5) {
  using namespace divider_floor_detail;
  // 1024 operands (8 KiB, in the L1 cache): half squared distances within 1% of d^2 (the
  // square root and division of the geometry), half overlaps of 1e-6 d .. 1e-2 d (the square
  // roots of the Hertz and damping terms and the history).
  std::vector<double> operands(1024);
  std::mt19937_64 generator(20261220);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (std::size_t i = 0; i < operands.size(); ++i) {
    operands[i] = i % 2 == 0 ? diameter * diameter * (0.99 + 0.01 * unit(generator))
                             : diameter * std::pow(10.0, -6.0 + 4.0 * unit(generator));
  }
  double best = seconds_per_element<4>(mix, operands, repeats);
  if (__builtin_cpu_supports("avx512f")) {
    best = std::min(best, seconds_per_element<8>(mix, operands, repeats));
  }
  return best;
}

}  // namespace orowan::bench
