#pragma once
// Which compilation of the kernel's hot loops (kernel_loops.hpp) a process runs: its "kernel
// path".
//
// The loops are compiled for the build's baseline (-march=OROWAN_ARCH, x86-64-v3 by default)
// and, in builds with OROWAN_AVX512_PATH, a second time for x86-64-v4 (AVX-512: +28% at
// mu_p = 0, +39% with friction on the development machine). A path is named by its -march
// ("x86-64-v3", "x86-64-v4"; "v3", "v4" for short). At start-up the process takes the fastest
// path its CPU runs, or the one OROWAN_KERNEL_PATH names (auto, or a path's name): asking for a
// path the CPU cannot run, or one this build lacks, is refused with a message, never attempted.
// The AVX-512 code is only ever entered after the CPU has said it supports it.
//
// The two paths give the same physics but not the same bits (vector widths change the order
// of the virial sums, ~1e-15 relative), so a campaign records its path and is continued on it
// only (engine/store/kernel_path_provenance.hpp).

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "kernel_loops.hpp"

namespace orowan::kernel {

enum class KernelPath { baseline, avx512 };

// A request that cannot be served: an unknown name, a path not built, or one the CPU lacks.
struct KernelPathError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// What of the CPU the paths depend on.
struct CpuFeatures {
  bool avx512 = false;  // x86-64-v4: AVX512F, BW, CD, DQ and VL
};
CpuFeatures this_cpu();

// "x86-64-v3" (the baseline: OROWAN_ARCH) or "x86-64-v4".
std::string kernel_path_name(KernelPath path);
// The paths compiled into this build, baseline first.
std::vector<KernelPath> built_kernel_paths();
// Whether a CPU with `cpu` runs `path` (built or not).
bool runs_on(KernelPath path, const CpuFeatures& cpu);

// The built path named `name` (a path's name or its short form), if any.
std::optional<KernelPath> built_kernel_path_named(std::string_view name);

// The path for `request` ("auto": the fastest built path `cpu` runs; else a path's name or its
// short form) on `cpu`. Throws KernelPathError, naming the request and what is possible.
KernelPath choose_kernel_path(std::string_view request, const CpuFeatures& cpu);

// The environment variable that forces a path, and its value ("auto" when unset or empty).
inline constexpr const char* kernel_path_variable = "OROWAN_KERNEL_PATH";
std::string kernel_path_request();

// The path of this process: chosen on first use from kernel_path_request() and this_cpu()
// (throws KernelPathError then if the request cannot be served), or as pinned since.
KernelPath active_kernel_path();
// Makes `path` the process's path from now on (a resumed campaign continues on its recorded
// path); throws KernelPathError if this build or CPU cannot run it. Simulations constructed
// afterwards use it.
void pin_kernel_path(KernelPath path);

// The loops of `path`; throws KernelPathError if this build or CPU cannot run it.
const KernelLoops& kernel_loops(KernelPath path);

// One line for `orowan --version` and logs, e.g. "kernel path x86-64-v4 (auto; built:
// x86-64-v3, x86-64-v4; CPU has AVX-512: yes)"; names the problem if the request fails.
std::string kernel_path_summary();

}  // namespace orowan::kernel
