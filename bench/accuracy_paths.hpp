#pragma once
// The kernel paths the speed-against-error report compares: ways of evaluating the same scene
// that may trade error for speed (reduced precision, approximate contact laws, ...).
//
// The first path is the reference: the kernel as production runs use it (double precision,
// the frictionless fast path at mu_p = 0). It runs the whole time-step sweep; every other path
// runs each case it applies to at the default time step only, and the report gives its speed-up
// over the reference path at that time step and its deviation from the reference path's
// dt/2 run (the same yardstick as the time-step rows).
//
// A new kernel path is one more line in kernel_paths() below, e.g. for a reduced-precision
// pair loop:
//   {"float", "single-precision pair loop", always, [](Simulation& s) { s.set_precision(...); }},

#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "bench/accuracy_plan.hpp"
#include "kernel/simulation.hpp"

namespace orowan::bench {

struct KernelPath {
  std::string name;                                    // as given to --paths and written to the CSV
  std::string description;                             // one line for the table
  std::function<bool(const ShearCase&)> applies_to;    // cases where it differs at all
  std::function<void(kernel::Simulation&)> configure;  // called before start_shear
};

inline std::vector<KernelPath> kernel_paths() {
  const auto always = [](const ShearCase&) { return true; };
  const auto frictionless = [](const ShearCase& c) { return c.friction == 0.0; };
  return {
      {"exact", "double precision, only the contact law the case needs", always,
       [](kernel::Simulation&) {}},
      // Not approximate: what the frictionless fast path (no tangential history, torques or
      // spins at mu_p = 0) saves, with an error that must be zero within the statistics.
      {"general-law", "Hertz-Mindlin law with history at mu_p = 0 (no fast path)", frictionless,
       [](kernel::Simulation& s) { s.force_general_contact_law(true); }},
  };
}

// The paths named in `names` (the reference path first, whether named or not). Throws
// std::invalid_argument naming an unknown path and the known ones.
inline std::vector<KernelPath> select_kernel_paths(const std::vector<std::string>& names) {
  const std::vector<KernelPath> all = kernel_paths();
  std::vector<KernelPath> selected{all.front()};
  for (const std::string& name : names) {
    if (name == all.front().name) continue;
    bool found = false;
    for (const KernelPath& path : all) {
      if (path.name != name) continue;
      selected.push_back(path);
      found = true;
    }
    if (!found) {
      std::string known;
      for (const KernelPath& path : all) known += (known.empty() ? "" : ", ") + path.name;
      throw std::invalid_argument("--paths: unknown kernel path '" + name + "' (known: " + known +
                                  ")");
    }
  }
  return selected;
}

}  // namespace orowan::bench
