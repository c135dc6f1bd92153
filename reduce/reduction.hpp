#pragma once
// The reduction of a campaign: every done shear run reduced to its steady values
// (reduced_run.hpp), the plateau and empirical fits over them, and the collapse quality of
// v_d/v_s and of I. `orowan reduce` (app/reduce_command.cpp) = reduce_store + write_reduction
// + write_csv + the figure script.

#include <string>
#include <vector>

#include "reduce/collapse.hpp"
#include "reduce/empirical_fit.hpp"
#include "reduce/plateau_fit.hpp"
#include "reduce/reduced_run.hpp"
#include "reduce/store_reader.hpp"

namespace orowan::reduce {

// Which runs count as single-dislocation runs in the fits: the measured regime (one defect
// cluster gliding at the Orowan velocity, dislocation_glide.hpp) or the study's proxy
// N(6-Z) alpha^{3/2} <= threshold.
enum class RegimeSource { measured, proxy };

struct ReductionOptions {
  ReductionSettings settings;
  RegimeSource regime = RegimeSource::measured;
  bool include_invalid = false;  // fit runs whose validity verdict failed too
  PlateauSelection plateau;
  int collapse_degree = 3;  // of the master curve in log x (collapse.hpp)
};

// How the measured regime and the study's proxy agree over the reduced runs.
struct RegimeAgreement {
  std::size_t both = 0, measured_only = 0, proxy_only = 0, neither = 0;
};

struct Reduction {
  ReductionOptions options;
  StoreRunCounts counts;
  std::vector<ReducedRun> runs;
  std::size_t invalid = 0;   // runs whose validity verdict failed
  std::size_t left_out = 0;  // of which left out of the fits (0 with include_invalid)
  RegimeAgreement regime_agreement;
  PlateauFit plateau;  // over options.plateau
  std::vector<PlateauFit> plateau_by_size_and_restitution;
  EmpiricalFit empirical;  // over the single-dislocation runs with mu_b > 0
  // Over every run with mu_b > 0, grouped by (mu_p, e): alpha and size vary inside a group.
  CollapseQuality collapse_velocity_ratio;  // x = v_d / v_s
  CollapseQuality collapse_inertial;        // x = I
};

// The fits and collapse measures over already reduced runs; marks the runs used by each fit
// and sets their empirical_mu_b / empirical_rate_term.
Reduction fit_reduced_runs(std::vector<ReducedRun> runs, const ReductionOptions& options);

// Reads the store at `path`, reduces every done shear run, then fit_reduced_runs.
// `legacy_material` reads the material of stores older than the /campaign attributes.
Reduction reduce_store(const std::string& path, const ReductionOptions& options,
                       const StoreReader::LegacyMaterial& legacy_material = {});

// Replaces /results/reduced in the store with the reduced table (one 1-D dataset per column,
// reduced_columns.hpp) and records the settings, fits and collapse measures as attributes of
// that group (docs/reduce.md).
void write_reduction(const std::string& store_path, const Reduction& reduction);

// The reduced table as CSV (header line of column names, one line per run).
void write_csv(const std::string& path, const std::vector<ReducedRun>& runs);

// The CSV's units beside it: "<csv without .csv>.units.csv", one row per column of the CSV
// (column, units with "1" for dimensionless, description), so the table itself stays one header
// row that every CSV reader takes.
std::string csv_units_path(const std::string& csv_path);
void write_csv_units(const std::string& path);

}  // namespace orowan::reduce
