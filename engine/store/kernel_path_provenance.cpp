#include "engine/store/kernel_path_provenance.hpp"

#include <fmt/format.h>

#include <utility>

#include "hdf5/object.hpp"
#include "store/store_layout.hpp"

namespace orowan::engine {
namespace {

KernelPathContinuation refused(std::string reason) {
  return {.path = std::nullopt, .refusal = std::move(reason)};
}

}  // namespace

std::string store_kernel_path(const hdf5::File& file) {
  const hdf5::Group provenance = hdf5::Group::open(file, store_layout::provenance);
  if (!hdf5::has_attribute(provenance, store_layout::kernel_path_attribute)) return {};
  return hdf5::read_string_attribute(provenance, store_layout::kernel_path_attribute);
}

KernelPathContinuation continue_on_kernel_path(const std::string& store_path,
                                               const std::string& campaign_path,
                                               const std::string& request,
                                               const kernel::CpuFeatures& cpu) {
  if (campaign_path.empty()) return {};
  const std::optional<kernel::KernelPath> recorded = kernel::built_kernel_path_named(campaign_path);
  if (!recorded) {
    return refused(fmt::format(
        "the campaign in {} runs on the kernel path {}, which this build lacks; continue "
        "it with a build that has it",
        store_path, campaign_path));
  }
  if (!request.empty() && request != "auto") {
    std::string requested;
    try {
      requested = kernel::kernel_path_name(kernel::choose_kernel_path(request, cpu));
    } catch (const kernel::KernelPathError& error) {
      requested = fmt::format("{} ({})", request, error.what());
    }
    if (requested != campaign_path) {
      return refused(fmt::format(
          "the campaign in {} runs on the kernel path {}, and this process is asked to run "
          "{} ({}={}): the two agree to rounding, not bit for bit, so a campaign stays "
          "on its path. Unset {} (auto continues on the campaign's path) or set it to {}",
          store_path, campaign_path, requested, kernel::kernel_path_variable, request,
          kernel::kernel_path_variable, campaign_path));
    }
  }
  if (!kernel::runs_on(*recorded, cpu)) {
    return refused(fmt::format(
        "the campaign in {} runs on the kernel path {}, which this CPU cannot run (it has "
        "no AVX-512): continue it on a machine whose CPU has AVX-512",
        store_path, campaign_path));
  }
  return {.path = recorded, .refusal = {}};
}

}  // namespace orowan::engine
