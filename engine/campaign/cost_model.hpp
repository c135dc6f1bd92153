#pragma once
// Expected cost of a run: particle count x steps / measured kernel speed.
//
// The kernel's cost per step is its pair loop over ~3 contacts per particle (every particle,
// mobile and wall, is in the loop), so the time of a run is close to
//   core-seconds = particle_count * steps / speed,
// with one speed for the frictionless law (mu_p = 0: relaxations and frictionless shear; no
// tangential history, torques or spins) and one for the Hertz-Mindlin law with friction.
//
// The speeds are those of the kernel path the process runs (kernel/kernel_path.hpp): the
// x86-64-v4 (AVX-512) compilation of the hot loops is faster than the baseline's, and a node
// takes it when its CPU has AVX-512.
//
// Recalibrating: the kernel gets faster, and clusters differ. `orowan plan --calibrate` times
// the kernel on this machine (the (100,40) crystal, alpha 0.05, e 0.4, shear rate 1) on the
// active path (OROWAN_KERNEL_PATH=v3 or v4 to choose) and prints both speeds; put them into the
// path's `*_kernel_speed` below (with the date, machine and kernel commit), or pass them to
// `orowan plan --speed-frictionless/--speed-frictional` for another machine. Nothing else
// holds the numbers.

#include <cstddef>

#include "kernel/kernel_path.hpp"
#include "kernel/scene.hpp"

namespace orowan::engine {

struct PlannedRun;

struct KernelSpeed {
  double frictionless = 0.0;  // particle-steps per second of one core, mu_p = 0
  double frictional = 0.0;    // particle-steps per second of one core, mu_p > 0
};

// Baseline path (x86-64-v3). Measured 2026-12-14 with `orowan plan --calibrate` on the 2-core
// development machine (x86-64-v3 Release build, kernel with the vectorised frictional loop; CPU
// time, so the load of other processes counts only through shared caches): 8.1-8.3e7 and
// 3.2-3.4e7 particle-steps/s over three repeats. The 90 runs of campaigns/demo.yaml, run one by
// one with the kernel, took 792 core-seconds against an estimate of 769; single runs took
// 0.8-1.7x their estimate, the slow end at high shear rates (10-20 /s): fast walls make the
// neighbour list rebuild often, which this model leaves out.
inline constexpr KernelSpeed baseline_kernel_speed{.frictionless = 8.0e7, .frictional = 3.2e7};
// AVX-512 path (x86-64-v4): the baseline's speeds times the ratios of the two paths measured
// alternately with `orowan plan --calibrate` on 2026-12-20 (same machine, load ~13 on its 2
// cores, so only the ratios are worth quoting): frictionless 0.96-1.04 (Zen 4 splits a 512-bit
// square root or division in two, and the frictionless pass is bound by them), frictional
// 1.16-1.26 (the tangential stage gains from the masks and the 32 vector registers).
inline constexpr KernelSpeed avx512_kernel_speed{.frictionless = 8.0e7, .frictional = 3.8e7};

// The calibrated speeds of `path`, by default of the path this process runs.
KernelSpeed calibrated_kernel_speed(kernel::KernelPath path = kernel::active_kernel_path());

// All particles the kernel integrates or evaluates: mobile ones and both wall rows.
std::size_t particle_count(const kernel::BicrystalShape& shape, const kernel::Material& material);

// core-seconds of `steps` steps of `particles` particles.
double core_seconds(double particles, double steps, bool frictional, const KernelSpeed& speed);

// Whether a run uses the frictional law (shear with mu_p > 0; relaxations are at mu_p = 0).
bool is_frictional(const PlannedRun& run);
double particle_steps(const PlannedRun& run);
double estimated_core_seconds(const PlannedRun& run,
                              const KernelSpeed& speed = calibrated_kernel_speed());

}  // namespace orowan::engine
