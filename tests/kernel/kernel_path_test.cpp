// The kernel paths (kernel/kernel_path.hpp): which compilation of the hot loops a process runs,
// and that the two compilations compute the same physics.
//
// Choice: with a CPU described by hand (CpuFeatures), "auto" takes the AVX-512 path only where
// the CPU has AVX-512, and a request for it elsewhere is refused with a message (never
// attempted). Results (reference: the pair loop compiled in this test's own file, with the
// baseline -march and the kernel's flags, i.e. what a baseline-only build computes):
//   - the baseline path gives the same forces, torques, history and virial bit for bit;
//   - the AVX-512 path (skipped on a CPU without AVX-512) the same to 1e-12 relative: the IEEE
//     operations per pair are the same (no FMA contraction, correctly rounded sqrt and
//     division), only the vector width changes the order of the virial sums (~1e-16 x the
//     number of pairs); any real difference of the code would exceed it by orders;
//   - 2000 shear steps with friction on each path agree to 1e-12 d in the positions and 1e-10
//     relative in sigma_yy (rounding does not grow in this damped crystal: fast_path_test.cpp).

#include "kernel/kernel_path.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "kernel/contact_constants.hpp"
#include "kernel/hertz_mindlin_tsuji.hpp"
#include "kernel/pair_loop.hpp"
#include "kernel/simulation.hpp"
#include "small_relaxed_crystal.hpp"

namespace orowan::kernel::test {
namespace {

constexpr CpuFeatures without_avx512{.avx512 = false};
constexpr CpuFeatures with_avx512{.avx512 = true};

bool avx512_built() {
  const auto paths = built_kernel_paths();
  return std::find(paths.begin(), paths.end(), KernelPath::avx512) != paths.end();
}

TEST(KernelPath, AutoTakesAvx512OnlyWhereTheCpuHasIt) {
  EXPECT_EQ(choose_kernel_path("auto", without_avx512), KernelPath::baseline);
  EXPECT_EQ(choose_kernel_path("", without_avx512), KernelPath::baseline);
  EXPECT_EQ(choose_kernel_path("auto", with_avx512),
            avx512_built() ? KernelPath::avx512 : KernelPath::baseline);
}

TEST(KernelPath, Avx512OnACpuWithoutItIsRefused) {
  if (!avx512_built()) GTEST_SKIP() << "built without OROWAN_AVX512_PATH";
  for (const char* request : {"v4", "x86-64-v4"}) {
    try {
      choose_kernel_path(request, without_avx512);
      ADD_FAILURE() << request << " was granted on a CPU without AVX-512";
    } catch (const KernelPathError& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find("x86-64-v4 needs a CPU with AVX-512"), std::string::npos) << message;
      EXPECT_NE(message.find("OROWAN_KERNEL_PATH=auto"), std::string::npos) << message;
    }
  }
  EXPECT_EQ(choose_kernel_path("v4", with_avx512), KernelPath::avx512);
  EXPECT_EQ(kernel_path_name(KernelPath::avx512), "x86-64-v4");
}

TEST(KernelPath, TheBaselineRunsEverywhereByNameOrShortForm) {
  const std::string baseline = kernel_path_name(KernelPath::baseline);
  EXPECT_EQ(choose_kernel_path(baseline, with_avx512), KernelPath::baseline);
  EXPECT_EQ(choose_kernel_path(baseline, without_avx512), KernelPath::baseline);
  if (baseline == "x86-64-v3") {
    EXPECT_EQ(choose_kernel_path("v3", with_avx512), KernelPath::baseline);
  }
  EXPECT_EQ(built_kernel_path_named(baseline), KernelPath::baseline);
  EXPECT_FALSE(built_kernel_path_named("x86-64-v9").has_value());
}

TEST(KernelPath, UnknownNamesAreRefusedListingTheChoices) {
  try {
    choose_kernel_path("v5", with_avx512);
    ADD_FAILURE() << "v5 was granted";
  } catch (const KernelPathError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("OROWAN_KERNEL_PATH=v5 names no kernel path"), std::string::npos)
        << message;
    EXPECT_NE(message.find(kernel_path_name(KernelPath::baseline)), std::string::npos) << message;
  }
}

TEST(KernelPath, SimulationsRunTheActivePathUnlessToldOtherwise) {
  const Simulation simulation(small_crystal_scene());
  EXPECT_EQ(simulation.kernel_path(), active_kernel_path());
  EXPECT_NE(kernel_path_summary().find("kernel path " + kernel_path_name(active_kernel_path())),
            std::string::npos)
      << kernel_path_summary();
}

// One frictional force evaluation on a sheared state, through `loops` and through the pair loop
// compiled here.
struct Evaluation {
  Particles particles;
  TangentialHistory history;
  PairSums sums;
};

struct ShearedState {
  Simulation simulation = small_relaxed_crystal();
  TangentialHistory run_history;
  ContactConstants constants;
  ShearedState() {
    simulation.start_shear({.shear_rate = 1.0, .friction = 0.1});
    simulation.advance(500);
    simulation.tangential_history().to_run_order(simulation.neighbor_list(), run_history);
    const Scene& scene = simulation.scene();
    constants = make_contact_constants(scene.material, scene.restitution, 0.1, scene.time_step);
  }
  Evaluation through(const KernelLoops* loops) const {
    Evaluation e{simulation.particles(), run_history, {}};
    PairScratch scratch;
    const NeighborList& list = simulation.neighbor_list();
    size_pair_buffers(pair_loop_shape<HertzMindlinTsuji>(true, false), list, e.particles.size(),
                      scratch, nullptr);
    const PairLoopOutputs outputs{.sums = &e.sums};
    if (loops != nullptr) {
      loops->pair_forces(constants, ContactLawKind::hertz_mindlin_tsuji, list, e.particles,
                         e.history, true, scratch, outputs);
    } else {
      compute_pair_forces(HertzMindlinTsuji{constants}, list, e.particles, e.history, true, scratch,
                          outputs);
    }
    return e;
  }
};

// Largest |a - b| / scale over the arrays of two evaluations (forces over the largest force,
// torques over the largest torque, history over the largest history).
double largest_relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double scale = 0.0, difference = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    scale = std::max(scale, std::fabs(a[i]));
    difference = std::max(difference, std::fabs(a[i] - b[i]));
  }
  return scale > 0.0 ? difference / scale : difference;
}

TEST(KernelPath, TheBaselinePathIsBitForBitTheBaselineBuild) {
  const ShearedState state;
  const Evaluation reference = state.through(nullptr);
  const Evaluation baseline = state.through(&kernel_loops(KernelPath::baseline));
  EXPECT_EQ(baseline.particles.fx, reference.particles.fx);
  EXPECT_EQ(baseline.particles.fy, reference.particles.fy);
  EXPECT_EQ(baseline.particles.torque, reference.particles.torque);
  EXPECT_EQ(baseline.history.x, reference.history.x);
  EXPECT_EQ(baseline.sums.virial_xy, reference.sums.virial_xy);
  EXPECT_EQ(baseline.sums.virial_yy, reference.sums.virial_yy);
  EXPECT_GT(reference.sums.virial_yy, 0.0);  // a loaded crystal: the comparison means something
}

TEST(KernelPath, TheAvx512PathAgreesToRounding) {
  if (!avx512_built() || !this_cpu().avx512) GTEST_SKIP() << "no AVX-512 path or CPU here";
  const ShearedState state;
  const Evaluation reference = state.through(nullptr);
  const Evaluation avx512 = state.through(&kernel_loops(KernelPath::avx512));
  EXPECT_LT(largest_relative_difference(avx512.particles.fx, reference.particles.fx), 1e-12);
  EXPECT_LT(largest_relative_difference(avx512.particles.fy, reference.particles.fy), 1e-12);
  EXPECT_LT(largest_relative_difference(avx512.particles.torque, reference.particles.torque),
            1e-12);
  EXPECT_LT(largest_relative_difference(avx512.history.x, reference.history.x), 1e-12);
  EXPECT_NEAR(avx512.sums.virial_xy, reference.sums.virial_xy,
              1e-12 * std::fabs(reference.sums.virial_yy));
  EXPECT_NEAR(avx512.sums.virial_yy, reference.sums.virial_yy,
              1e-12 * std::fabs(reference.sums.virial_yy));
}

TEST(KernelPath, ShearRunsOnBothPathsAgree) {
  if (!avx512_built() || !this_cpu().avx512) GTEST_SKIP() << "no AVX-512 path or CPU here";
  const Simulation relaxed = small_relaxed_crystal();
  for (const double friction : {0.0, 0.1}) {
    Simulation baseline = relaxed, avx512 = relaxed;
    baseline.use_kernel_path(KernelPath::baseline);
    avx512.use_kernel_path(KernelPath::avx512);
    EXPECT_EQ(avx512.kernel_path(), KernelPath::avx512);
    for (Simulation* s : {&baseline, &avx512}) {
      s->start_shear({.shear_rate = 1.0, .friction = friction});
      s->advance(2000, 100);
    }
    const double d = relaxed.scene().material.diameter;
    EXPECT_LT(max_position_difference(baseline.particles(), avx512.particles()), 1e-12 * d)
        << "mu_p " << friction;
    const double sigma_yy = baseline.last_observables().sigma_yy;
    EXPECT_GT(sigma_yy, 0.0);
    EXPECT_NEAR(avx512.last_observables().sigma_yy, sigma_yy, 1e-10 * sigma_yy)
        << "mu_p " << friction;
  }
}

}  // namespace
}  // namespace orowan::kernel::test
