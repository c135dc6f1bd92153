// The rule by which a campaign continues on its kernel path (kernel_path_provenance.hpp), for
// CPUs described by hand: pinned to the recorded path when the request is auto and the CPU runs
// it; refused, naming the store and both paths, when forced to another or when the CPU lacks it.

#include "engine/store/kernel_path_provenance.hpp"

#include <gtest/gtest.h>

#include <string>

namespace orowan::engine {
namespace {

using kernel::KernelPath;
constexpr kernel::CpuFeatures with_avx512{.avx512 = true};
constexpr kernel::CpuFeatures without_avx512{.avx512 = false};
const std::string baseline = kernel::kernel_path_name(KernelPath::baseline);

bool has_avx512_path() {
  return kernel::built_kernel_path_named("x86-64-v4").has_value();
}

TEST(KernelPathProvenance, AnUnrecordedPathPinsNothing) {
  const KernelPathContinuation c = continue_on_kernel_path("old.h5", "", "v3", with_avx512);
  EXPECT_FALSE(c.path.has_value());
  EXPECT_TRUE(c.refusal.empty());
}

TEST(KernelPathProvenance, AutoIsPinnedToTheRecordedPath) {
  const KernelPathContinuation c = continue_on_kernel_path("a.h5", baseline, "auto", with_avx512);
  EXPECT_EQ(c.path, KernelPath::baseline);
  EXPECT_TRUE(c.refusal.empty()) << c.refusal;
  if (!has_avx512_path()) GTEST_SKIP() << "built without the AVX-512 path";
  EXPECT_EQ(continue_on_kernel_path("a.h5", "x86-64-v4", "auto", with_avx512).path,
            KernelPath::avx512);
  EXPECT_EQ(continue_on_kernel_path("a.h5", "x86-64-v4", "v4", with_avx512).path,
            KernelPath::avx512);
}

TEST(KernelPathProvenance, AnotherForcedPathIsRefusedNamingBoth) {
  if (!has_avx512_path()) GTEST_SKIP() << "built without the AVX-512 path";
  const KernelPathContinuation c = continue_on_kernel_path("a.h5", "x86-64-v4", "v3", with_avx512);
  EXPECT_FALSE(c.path.has_value());
  EXPECT_NE(c.refusal.find("the campaign in a.h5 runs on the kernel path x86-64-v4, and this "
                           "process is asked to run x86-64-v3 (OROWAN_KERNEL_PATH=v3)"),
            std::string::npos)
      << c.refusal;
  const KernelPathContinuation back = continue_on_kernel_path("b.h5", baseline, "v4", with_avx512);
  EXPECT_NE(back.refusal.find("asked to run x86-64-v4"), std::string::npos) << back.refusal;
}

TEST(KernelPathProvenance, ARecordedPathTheCpuLacksIsRefused) {
  if (!has_avx512_path()) GTEST_SKIP() << "built without the AVX-512 path";
  const KernelPathContinuation c =
      continue_on_kernel_path("a.h5", "x86-64-v4", "auto", without_avx512);
  EXPECT_FALSE(c.path.has_value());
  EXPECT_NE(c.refusal.find("x86-64-v4, which this CPU cannot run"), std::string::npos) << c.refusal;
  // Forcing it there is refused too, with the CPU's reason.
  const KernelPathContinuation forced =
      continue_on_kernel_path("a.h5", "x86-64-v4", "v4", without_avx512);
  EXPECT_NE(forced.refusal.find("needs a CPU with AVX-512"), std::string::npos) << forced.refusal;
}

TEST(KernelPathProvenance, APathThisBuildLacksIsRefused) {
  const KernelPathContinuation c =
      continue_on_kernel_path("a.h5", "x86-64-v9", "auto", with_avx512);
  EXPECT_NE(c.refusal.find("x86-64-v9, which this build lacks"), std::string::npos) << c.refusal;
}

}  // namespace
}  // namespace orowan::engine
