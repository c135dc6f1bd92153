#include "kernel_path.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <optional>

#ifndef OROWAN_BASELINE_ARCH
#error "kernel/CMakeLists.txt defines OROWAN_BASELINE_ARCH (the baseline -march)"
#endif

namespace orowan::kernel {
namespace {

constexpr const char* avx512_arch = "x86-64-v4";

// The short form of an x86-64 level: "x86-64-v3" -> "v3"; other names have none.
std::string short_name(const std::string& name) {
  constexpr std::string_view prefix = "x86-64-";
  return name.starts_with(prefix) ? name.substr(prefix.size()) : name;
}

std::string names_of(const std::vector<KernelPath>& paths) {
  std::string names;
  for (const KernelPath path : paths) names += (names.empty() ? "" : ", ") + kernel_path_name(path);
  return names;
}

bool is_built(KernelPath path) {
  for (const KernelPath built : built_kernel_paths()) {
    if (built == path) return true;
  }
  return false;
}

// Throws unless this build has `path` and `cpu` runs it.
void require_runnable(KernelPath path, const CpuFeatures& cpu) {
  if (!is_built(path)) {
    throw KernelPathError(
        fmt::format("the kernel path {} is not in this build (built: {}); configure with "
                    "-DOROWAN_AVX512_PATH=ON to add it",
                    kernel_path_name(path), names_of(built_kernel_paths())));
  }
  if (!runs_on(path, cpu)) {
    throw KernelPathError(fmt::format(
        "the kernel path {} needs a CPU with AVX-512 (AVX512F/BW/CD/DQ/VL), and this one has "
        "none; use {}=auto or {}",
        kernel_path_name(path), kernel_path_variable, kernel_path_name(KernelPath::baseline)));
  }
}

std::optional<KernelPath>& pinned_path() {
  static std::optional<KernelPath> path;
  return path;
}

}  // namespace

CpuFeatures this_cpu() {
  CpuFeatures cpu;
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  __builtin_cpu_init();
  cpu.avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
               __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx512dq") &&
               __builtin_cpu_supports("avx512vl");
#endif
  return cpu;
}

std::string kernel_path_name(KernelPath path) {
  return path == KernelPath::baseline ? OROWAN_BASELINE_ARCH : avx512_arch;
}

std::vector<KernelPath> built_kernel_paths() {
#ifdef OROWAN_HAS_AVX512_PATH
  return {KernelPath::baseline, KernelPath::avx512};
#else
  return {KernelPath::baseline};
#endif
}

bool runs_on(KernelPath path, const CpuFeatures& cpu) {
  // The baseline is what the whole binary is compiled for: if the CPU lacks it, nothing runs.
  return path == KernelPath::baseline || cpu.avx512;
}

KernelPath choose_kernel_path(std::string_view request, const CpuFeatures& cpu) {
  if (request.empty() || request == "auto") {
    const std::vector<KernelPath> built = built_kernel_paths();
    for (auto path = built.rbegin(); path != built.rend(); ++path) {
      if (runs_on(*path, cpu)) return *path;
    }
    return KernelPath::baseline;
  }
  // The built paths first: in a build whose baseline is x86-64-v4 "v4" is the baseline.
  std::vector<KernelPath> candidates = built_kernel_paths();
  if (!is_built(KernelPath::avx512)) candidates.push_back(KernelPath::avx512);
  for (const KernelPath path : candidates) {
    const std::string name = kernel_path_name(path);
    if (request == name || request == short_name(name)) {
      require_runnable(path, cpu);
      return path;
    }
  }
  throw KernelPathError(fmt::format("{}={} names no kernel path: use auto or one of {}",
                                    kernel_path_variable, request, names_of(built_kernel_paths())));
}

std::optional<KernelPath> built_kernel_path_named(std::string_view name) {
  for (const KernelPath path : built_kernel_paths()) {
    const std::string path_name = kernel_path_name(path);
    if (name == path_name || name == short_name(path_name)) return path;
  }
  return std::nullopt;
}

std::string kernel_path_request() {
  const char* value = std::getenv(kernel_path_variable);
  return value == nullptr || *value == '\0' ? "auto" : value;
}

KernelPath active_kernel_path() {
  std::optional<KernelPath>& path = pinned_path();
  if (!path) path = choose_kernel_path(kernel_path_request(), this_cpu());
  return *path;
}

void pin_kernel_path(KernelPath path) {
  require_runnable(path, this_cpu());
  pinned_path() = path;
}

const KernelLoops& kernel_loops(KernelPath path) {
  require_runnable(path, this_cpu());
#ifdef OROWAN_HAS_AVX512_PATH
  if (path == KernelPath::avx512) return avx512_kernel_loops();
#endif
  return baseline_kernel_loops();
}

std::string kernel_path_summary() {
  const std::string built = names_of(built_kernel_paths());
  const std::string cpu = this_cpu().avx512 ? "yes" : "no";
  try {
    return fmt::format("kernel path {} ({}={}; built: {}; CPU has AVX-512: {})",
                       kernel_path_name(active_kernel_path()), kernel_path_variable,
                       kernel_path_request(), built, cpu);
  } catch (const KernelPathError& error) {
    return fmt::format("kernel path: none ({}; built: {}; CPU has AVX-512: {})", error.what(),
                       built, cpu);
  }
}

}  // namespace orowan::kernel
