#pragma once
// A campaign: the YAML file a user writes (campaigns/*.yaml), parsed and validated.
// Contract shared by the planner, the MPI farm, the store and the reducer.

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "kernel/material.hpp"

namespace orowan::engine {

// Invalid campaign input. what() names the file, the line and column (from yaml-cpp), the key
// and what is expected, e.g.
//   "campaigns/x.yaml:12:24: grid.alpha[2]: 0.7: must be in (0, 0.5) (overlap in units of d)"
// (format and checks: docs/campaigns.md). The two parts are kept apart too, so that the
// command line can print "<location>: error: <problem>" as compilers do.
class CampaignError : public std::runtime_error {
 public:
  // `location`: "<file>:<line>:<column>", or the file alone; `problem`: the rest.
  CampaignError(const std::string& location, const std::string& problem)
      : std::runtime_error(location + ": " + problem), location_(location), problem_(problem) {}
  const std::string& location() const { return location_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string location_, problem_;
};

// Stopping a shear run before shear_steps once its answer is known (protocol.adaptive_stop;
// the rule: engine/farm/stopping_rule.hpp). At every multiple of check_interval steps, once the
// recorded strain reaches min_strain, mu_b = -sigma_xy / sigma_yy is estimated from the
// recorded series exactly as the reducer does (mean over the final window_fraction of the
// series, block-averaged error of the ratio: stats/steady_value.hpp); the run stops when that
// window is steady and error / |mu_b| <= target_relative_error.
struct AdaptiveStop {
  double target_relative_error = 0.0;  // in (0, 1)
  double min_strain = 0.0;             // shear strain before which a run never stops, >= 0
  long check_interval = 0;             // [steps], a positive multiple of record_interval
  double window_fraction = 0.0;        // in (0, 1]: the reducer's --window-fraction
  bool operator==(const AdaptiveStop&) const = default;
};

struct Protocol {
  long relaxation_steps = 0;     // steps of the relaxation at mu_p = 0
  long shear_steps = 0;          // steps of every shear run (the most an adaptive run takes)
  long record_interval = 0;      // steps between two recorded observables (shear runs)
  long checkpoint_interval = 0;  // steps between two checkpoints of a running run
  std::optional<AdaptiveStop> adaptive_stop;  // absent: every shear run takes shear_steps
  // Steps between two stored configurations of a shear run (engine/store/snapshot_series.hpp),
  // a positive multiple of record_interval, <= shear_steps; absent: no snapshots are kept.
  std::optional<long> snapshot_interval;
  bool operator==(const Protocol&) const = default;
};

// One product of parameter lists. A campaign holds one grid (`grid:` a map) or several
// (`grid:` a list of maps): its runs are the union of their products, each run once.
struct Grid {
  std::vector<std::array<int, 2>> sizes;  // [N_x, N_y]
  std::vector<double> alpha;
  std::vector<double> shear_rate;   // [1/s]
  std::vector<double> friction;     // mu_p
  std::vector<double> restitution;  // nominal e
  bool operator==(const Grid&) const = default;
};

// How each run's time step is chosen (engine/campaign/run_timing.hpp).
//   fixed:  every run at dt = max (the study's protocol, `time_step: 8.9e-6`);
//   stable: each run at dt <= min(max, safety x dt_bound(alpha), and for mu_p > 0
//           safety x dt_spin(alpha, e)) (kernel/stability.hpp), its step counts scaled so that
//           it covers the same simulated time and records at the same times and strains.
enum class TimeStepPolicy { fixed, stable };

struct TimeStep {
  double max = 8.9e-6;  // [s]
  TimeStepPolicy policy = TimeStepPolicy::fixed;
  double safety = 0.9;  // stable only, in (0, 1]
  bool operator==(const TimeStep&) const = default;
};

struct Campaign {
  std::string name;
  std::string store;        // path of the HDF5 store, relative to the working directory
  std::string source_path;  // file it was read from
  std::string source_text;  // the YAML text as read (stored verbatim in the store)
  kernel::Material material;
  TimeStep time_step;
  Protocol protocol;
  std::vector<Grid> grids;  // at least one
};

// Reads and validates; throws CampaignError on the first problem found.
// `allow_unstable_time_step` skips only the time-step stability bound (`orowan run
// --allow-unstable-time-step`: the blow-up detector still watches every run).
Campaign load_campaign(const std::string& path, bool allow_unstable_time_step = false);
Campaign parse_campaign(const std::string& yaml_text, const std::string& source_path,
                        bool allow_unstable_time_step = false);

}  // namespace orowan::engine
