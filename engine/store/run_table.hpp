#pragma once
// The run table (/results/runs, one row per planned run, relaxations first) and the per-run
// provenance table (/provenance/runs), as columns of the store.
//
// The parameter columns are written once, when the store is created. The state columns
// (status, steps_done, failure_*, stop_reason, series_length, stop_*) and the provenance row of a
// run are written only by the master rank (rank 0), which holds the authoritative state of the
// campaign in memory; workers write only the series and particle states of the run they hold
// (series_table.hpp, state_table.hpp). So no two ranks ever write the same element.

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "engine/campaign/run_plan.hpp"
#include "hdf5/dataset.hpp"
#include "hdf5/object.hpp"
#include "kernel/phase_timers.hpp"
#include "store/store_layout.hpp"

namespace orowan::engine {

using store_layout::RunStatus;

// Where a run stands; a function of the run's parameters once it is done or failed.
struct RunRecord {
  RunStatus status = RunStatus::pending;
  std::int64_t steps_done = 0;     // steps completed (at the last checkpoint while running)
  std::int64_t failure_step = -1;  // step at which it blew up, -1 if it did not
  std::string failure_reason;      // why it failed ("" if it did not)
  std::string stop_reason;         // "completed" (all planned steps), "converged" (adaptive
                                   // stop before them), "failed"; "" while not ended
  std::int64_t series_length = 0;  // recorded rows written to /results/series (shear runs)
  // Shear runs once ended: the strain of the last record; adaptive runs also the stopping
  // rule's mu_b and error / |mu_b| there (engine/farm/stopping_rule.hpp). NaN if not known.
  double stop_strain = std::numeric_limits<double>::quiet_NaN();
  double stop_mu_b = std::numeric_limits<double>::quiet_NaN();
  double stop_relative_error = std::numeric_limits<double>::quiet_NaN();
};

// How and where a run was computed (not a function of the parameters).
struct ProvenanceRecord {
  std::string host;
  std::int64_t rank = -1;
  double wall_seconds = 0.0;               // summed over every job that worked on it
  double particle_steps_per_second = 0.0;  // particle_count * steps / wall_seconds
  std::string finished_utc;                // ISO 8601
  std::int64_t restarts = 0;               // times it was resumed from a checkpoint
  // Wall-clock seconds per phase of the step (kernel::StepPhase order) in the job that finished
  // the run, when timed; NaN when not.
  std::array<double, kernel::step_phase_count> phase_seconds = not_timed();

  static std::array<double, kernel::step_phase_count> not_timed() {
    std::array<double, kernel::step_phase_count> seconds;
    seconds.fill(std::numeric_limits<double>::quiet_NaN());
    return seconds;
  }
};

class RunTable {
 public:
  // Creates every column of both tables for `run_count` rows (collective through MPI-IO).
  static RunTable create(const hdf5::Object& file, std::size_t run_count);
  static RunTable open(const hdf5::Object& file);

  std::size_t size() const { return static_cast<std::size_t>(status_.row_count()); }

  // The parameter columns and the initial state (pending) of every run of `plan`.
  void write_parameters(const RunPlan& plan) const;
  void write_record(std::size_t row, const RunRecord& record) const;
  void write_provenance(std::size_t row, const ProvenanceRecord& record) const;

  std::vector<std::string> ids() const;
  std::vector<RunRecord> records() const;
  std::vector<ProvenanceRecord> provenance() const;
  std::vector<std::int64_t> planned_steps() const;

 private:
  RunTable(const hdf5::Object& file, bool create, std::size_t run_count);

  // Parameter columns, looked up by name when they are written.
  hdf5::Group runs_;
  hdf5::Group provenance_;
  hdf5::Dataset status_, steps_done_, failure_step_, failure_reason_, stop_reason_, series_length_;
  // Absent from stores written before adaptive stopping existed: then not written, read as NaN.
  bool has_stop_columns_ = false;
  hdf5::Dataset stop_strain_, stop_mu_b_, stop_relative_error_;
  hdf5::Dataset host_, rank_, wall_seconds_, speed_, finished_utc_, restarts_;
  // Absent from stores written before phase timing existed: then not written, read as NaN.
  bool has_phase_columns_ = false;
  std::array<hdf5::Dataset, kernel::step_phase_count> phase_seconds_;
};

}  // namespace orowan::engine
