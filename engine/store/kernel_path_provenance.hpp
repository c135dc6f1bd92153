#pragma once
// The determinism rule of kernel paths (kernel/kernel_path.hpp): a campaign runs on one path.
//
// The two compilations of the kernel's hot loops agree to rounding, not bit for bit, so a
// store records the path its runs ran on (/provenance kernel_path) and is only continued on it:
//   - a resume or extension with OROWAN_KERNEL_PATH unset (auto) is pinned to the recorded
//     path, if this build and CPU can run it, and refused if they cannot;
//   - one forced to another path is refused, naming the store, its path and the requested one;
//   - every rank of a campaign runs the campaign's path (the store's, or rank 0's for a new
//     store) by the same rule, so a worker on another kind of CPU cannot mix paths in a store.
// A store from before paths were recorded has no kernel_path: nothing is pinned (such a store
// was written by an older build, which build_provenance.hpp's rule already covers).

#include <optional>
#include <string>

#include "hdf5/file.hpp"
#include "kernel/kernel_path.hpp"

namespace orowan::engine {

// The path recorded in the store's /provenance; empty if the store predates it.
std::string store_kernel_path(const hdf5::File& file);

// How a process asking for `request` (OROWAN_KERNEL_PATH's value) on `cpu` continues a campaign
// whose path is `campaign_path` (empty: unrecorded) in `store_path`: the path to pin, or why not.
struct KernelPathContinuation {
  std::optional<kernel::KernelPath> path;  // pin to this one (unset: keep the active path)
  std::string refusal;                     // non-empty: refused, with what to do instead
};
KernelPathContinuation continue_on_kernel_path(const std::string& store_path,
                                               const std::string& campaign_path,
                                               const std::string& request,
                                               const kernel::CpuFeatures& cpu);

}  // namespace orowan::engine
