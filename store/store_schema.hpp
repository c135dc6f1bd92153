#pragma once
// Every dataset of the store, in one table: name, HDF5 type, unit, long name and description.
// The writer (engine/store/) creates the datasets from these tables and writes `units`,
// `long_name` and `description` attributes on each; docs/store.md's dataset list is generated
// from them (build/tests/store/store_schema_doc --write docs/store.md; the test
// store_schema_doc_current fails when they differ), and readers find the units in the file.
//
// Units are SI, "1" for a dimensionless number (counts, codes, indices and strings too), as in
// CF conventions. Row and column meanings are in docs/store.md.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string_view>

namespace orowan::store_schema {

enum class Type : std::uint8_t { int8, int64, float64, string };

struct Dataset {
  std::string_view name;
  Type type;
  std::size_t width;  // bytes of a fixed-length string (Type::string), else 0
  double fill;        // value of an element never written (cast to the type; strings: "")
  std::string_view units;
  std::string_view long_name;
  std::string_view description;
  // A column of codes 0, 1, ...: the word of each code, space-separated (CF `flag_meanings`;
  // the writer adds `flag_values` = 0, 1, ... of the dataset's type). Empty for other datasets.
  std::string_view flag_meanings = {};
};

inline constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Widths of the fixed-length string columns [bytes]; longer texts are cut.
inline constexpr std::size_t id_width = 16;
inline constexpr std::size_t failure_reason_width = 128;
inline constexpr std::size_t stop_reason_width = 64;
inline constexpr std::size_t host_width = 64;
inline constexpr std::size_t utc_width = 32;

// The names of the dimension scales (1-D int64 datasets of row or column indices), so that
// netCDF and xarray tools see named dimensions instead of phony ones.
inline constexpr std::string_view run_dimension = "run";
inline constexpr std::string_view record_dimension = "record";
inline constexpr std::string_view particle_dimension = "particle";
inline constexpr std::string_view snapshot_dimension = "snapshot";

// The scales themselves, one per dimension of each group (values: docs/store.md).
inline constexpr Dataset run_scale = {run_dimension,
                                      Type::int64,
                                      0,
                                      -1,
                                      "1",
                                      "run row",
                                      "row of the run in /results/runs (dimension scale `run`)"};
inline constexpr Dataset record_scale = {
    record_dimension,
    Type::int64,
    0,
    -1,
    "1",
    "record index",
    "record k, taken at step (k + 1) record_interval (dimension scale `record`)"};
inline constexpr Dataset particle_scale = {
    particle_dimension,
    Type::int64,
    0,
    -1,
    "1",
    "particle index",
    "index of the particle: bottom wall, mobile rows bottom to top, top wall; + 1 is the LAMMPS "
    "atom id (dimension scale `particle`)"};

inline constexpr Dataset snapshot_scale = {
    snapshot_dimension,
    Type::int64,
    0,
    -1,
    "1",
    "snapshot index",
    "snapshot k, taken at step (k + 1) snapshot_interval (dimension scale `snapshot`)"};

// /campaign/yaml: a string scalar of the campaign file's length.
inline constexpr Dataset campaign_yaml = {
    "yaml",
    Type::string,
    0,
    0,
    "1",
    "campaign file",
    "the campaign YAML as read (for an extended store: the file that extended it)"};

// /results/runs: the parameters, written when the store is created (in this order).
inline constexpr std::array run_parameters = {
    Dataset{"id", Type::string, id_width, 0, "1", "run identity",
            "hash of the run's parameters and the protocol (16 hex digits)"},
    Dataset{"kind", Type::int8, 0, 0, "1", "run kind", "0 relaxation, 1 shear", "relaxation shear"},
    Dataset{"relaxation_index", Type::int64, 0, 0, "1", "relaxation row",
            "shear run: row of its relaxation; relaxation: its own row"},
    Dataset{"N_x", Type::int64, 0, 0, "1", "columns", "columns of the lower half-crystal"},
    Dataset{"N_y", Type::int64, 0, 0, "1", "mobile rows", "mobile rows of particles"},
    Dataset{"N", Type::int64, 0, 0, "1", "mobile particles", "mobile particles, N_x N_y + N_y / 2"},
    Dataset{"particle_count", Type::int64, 0, 0, "1", "particles",
            "mobile particles and both wall rows (2 N_x + 1 more)"},
    Dataset{"steps", Type::int64, 0, 0, "1", "planned steps",
            "relaxation_steps or shear_steps of the protocol"},
    Dataset{"record_interval", Type::int64, 0, 0, "1", "record interval",
            "steps between two records"},
    Dataset{"alpha", Type::float64, 0, nan, "1", "overlap",
            "overlap of nearest neighbours in units of the diameter d"},
    Dataset{"shear_rate", Type::float64, 0, nan, "1/s", "shear rate",
            "imposed shear rate; 0 for relaxations"},
    Dataset{"friction", Type::float64, 0, nan, "1", "particle friction",
            "particle friction coefficient mu_p; 0 for relaxations"},
    Dataset{"restitution", Type::float64, 0, nan, "1", "restitution",
            "nominal normal restitution coefficient e"},
    Dataset{"time_step", Type::float64, 0, nan, "s", "time step",
            "the run's own dt (the time-step policy may set it below the campaign's max)"},
    Dataset{"L", Type::float64, 0, nan, "m", "period length", "periodic length L = N_x b"},
    Dataset{"H", Type::float64, 0, nan, "m", "height",
            "height between the wall rows, sqrt(3) (N_y + 1) b / 2"},
    Dataset{"b", Type::float64, 0, nan, "m", "lattice spacing", "b = (1 - alpha) d"},
    Dataset{"v_d", Type::float64, 0, nan, "m/s", "Orowan dislocation speed",
            "L H shear_rate / b; 0 for relaxations"},
    Dataset{"v_s", Type::float64, 0, nan, "m/s", "sound speed scale", "sqrt(E sqrt(alpha) / rho)"},
    Dataset{"shear_row", Type::int64, 0, -1, "1", "shear row",
            "shear run: its row in /results/series and /results/final (run row minus the "
            "number of relaxations); relaxation: -1"},
};

// /results/runs: the state, written by the master while the campaign runs.
inline constexpr std::array run_state = {
    Dataset{"status", Type::int8, 0, 0, "1", "status", "0 pending, 1 running, 2 done, 3 failed",
            "pending running done failed"},
    Dataset{"steps_done", Type::int64, 0, 0, "1", "steps done",
            "steps completed (at the last checkpoint while running)"},
    Dataset{"failure_step", Type::int64, 0, -1, "1", "failure step",
            "step at which the blow-up detector fired, -1 if it did not"},
    Dataset{"failure_reason", Type::string, failure_reason_width, 0, "1", "failure reason",
            "why the run failed; empty if it did not"},
    Dataset{"stop_reason", Type::string, stop_reason_width, 0, "1", "stop reason",
            "\"completed\", \"converged\" or \"failed\"; empty while not ended"},
    Dataset{"series_length", Type::int64, 0, 0, "1", "series length",
            "records written to /results/series (shear runs)"},
    Dataset{"stop_strain", Type::float64, 0, nan, "1", "strain at stop",
            "shear runs once ended: strain of the last record"},
    Dataset{"stop_mu_b", Type::float64, 0, nan, "1", "mu_b at stop",
            "adaptive shear runs: the stopping rule's bulk friction at the last record"},
    Dataset{"stop_relative_error", Type::float64, 0, nan, "1", "relative error at stop",
            "adaptive shear runs: standard error / |mu_b| of that estimate"},
};

// /provenance/runs: how and where each run was computed (same rows as /results/runs).
inline constexpr std::array provenance_runs = {
    Dataset{"host", Type::string, host_width, 0, "1", "host", "where the run finished"},
    Dataset{"rank", Type::int64, 0, -1, "1", "MPI rank",
            "the rank that finished the run, -1 if not yet"},
    Dataset{"wall_seconds", Type::float64, 0, 0, "s", "compute time",
            "wall-clock time over every job that worked on the run"},
    Dataset{"particle_steps_per_second", Type::float64, 0, 0, "1/s", "speed",
            "particle_count steps_done / wall_seconds"},
    Dataset{"finished_utc", Type::string, utc_width, 0, "1", "finished (UTC)",
            "ISO 8601 time the run ended"},
    Dataset{"restarts", Type::int64, 0, 0, "1", "restarts",
            "times the run was resumed from a checkpoint"},
    Dataset{"estimated_core_seconds", Type::float64, 0, 0, "s", "estimated cost",
            "the cost model's estimate used to schedule the run"},
};

// /provenance/runs/seconds_<phase>: wall-clock time of each phase of the time step
// (kernel/phase_timers.hpp, in its phase order) over the job that finished the run, when it was
// timed (`orowan run --profile`, `orowan simulate --profile`); NaN when it was not.
inline constexpr std::array provenance_phase_seconds = {
    Dataset{"seconds_kick_and_drift", Type::float64, 0, nan, "s", "kick and drift time",
            "first half kick and drift of the mobile particles; NaN: not timed"},
    Dataset{"seconds_wall", Type::float64, 0, nan, "s", "wall time",
            "the top wall following its protocol; NaN: not timed"},
    Dataset{"seconds_neighbours", Type::float64, 0, nan, "s", "neighbour list time",
            "rebuilds of the neighbour list; NaN: not timed"},
    Dataset{"seconds_forces", Type::float64, 0, nan, "s", "force time",
            "pair forces, torques and the final half kick; NaN: not timed"},
    Dataset{"seconds_energy_balance", Type::float64, 0, nan, "s", "energy balance time",
            "the energy meter's work integrals (when on); NaN: not timed"},
    Dataset{"seconds_measure", Type::float64, 0, nan, "s", "measurement time",
            "observables, health check and core samples; NaN: not timed"},
};

// /results/series/<name>: float64 [run, record], the recorded observables of every shear run
// (kernel/observables.hpp). The order is the order of RecordedSeries' columns.
inline constexpr std::array series = {
    Dataset{"step", Type::float64, 0, nan, "1", "step", "steps since the start of the shear"},
    Dataset{"strain", Type::float64, 0, nan, "1", "shear strain", "shear_rate t"},
    Dataset{"sigma_xx", Type::float64, 0, nan, "Pa", "stress xx",
            "virial stress of the mobile particles, compressive positive"},
    Dataset{"sigma_yy", Type::float64, 0, nan, "Pa", "stress yy",
            "normal stress across the layer, compressive positive"},
    Dataset{"sigma_xy", Type::float64, 0, nan, "Pa", "shear stress xy",
            "shear stress from r_x F_y"},
    Dataset{"sigma_yx", Type::float64, 0, nan, "Pa", "shear stress yx",
            "shear stress from r_y F_x (differs from sigma_xy with friction)"},
    Dataset{"coordination", Type::float64, 0, nan, "1", "coordination number",
            "mean touching neighbours Z of a mobile particle"},
    Dataset{"coordination_deficit", Type::float64, 0, nan, "1", "coordination deficit",
            "N (6 - Z): contacts missing from the perfect crystal"},
    Dataset{"kinetic_energy", Type::float64, 0, nan, "J", "kinetic energy",
            "translational + rotational, mobile particles"},
    Dataset{"elastic_energy", Type::float64, 0, nan, "J", "elastic energy",
            "(2/5) k_n xi^(5/2) over all touching pairs"},
    Dataset{"wall_force_x", Type::float64, 0, nan, "N", "wall force x",
            "total contact force on the top wall, x"},
    Dataset{"wall_force_y", Type::float64, 0, nan, "N", "wall force y",
            "total contact force on the top wall, y"},
    Dataset{"wall_displacement", Type::float64, 0, nan, "m", "wall displacement",
            "x displacement of the top wall since the shear began"},
    Dataset{"max_overlap", Type::float64, 0, nan, "m", "largest overlap",
            "largest overlap xi of a touching pair"},
    Dataset{"rotational_kinetic_energy", Type::float64, 0, nan, "J", "rotational kinetic energy",
            "(1/2) I omega^2 summed over the mobile particles"},
    Dataset{"dislocation_count", Type::float64, 0, nan, "1", "dislocations",
            "clusters of at least 6 mobile particles with Z != 6"},
    Dataset{"core_size", Type::float64, 0, nan, "1", "core size",
            "particles in the largest cluster (0: a perfect crystal)"},
    Dataset{"core_x", Type::float64, 0, nan, "m", "core position x",
            "centre of the largest cluster, unwrapped; NaN without a defect"},
    Dataset{"core_y", Type::float64, 0, nan, "m", "core position y",
            "centre of the largest cluster; NaN without a defect"},
};

// /results/relaxed/<name> [run, particle] and /results/final/<name> [run, particle]: the
// per-particle state; the float64 fields first (ParticleState's order), then contacts.
inline constexpr std::array particle_fields = {
    Dataset{"x", Type::float64, 0, nan, "m", "position x", "centre, periodic in x with period L"},
    Dataset{"y", Type::float64, 0, nan, "m", "position y", "centre, across the layer"},
    Dataset{"vx", Type::float64, 0, nan, "m/s", "velocity x", "raw velocity"},
    Dataset{"vy", Type::float64, 0, nan, "m/s", "velocity y", "raw velocity"},
    Dataset{"omega", Type::float64, 0, nan, "rad/s", "spin", "angular velocity about z"},
    Dataset{"contacts", Type::int64, 0, -1, "1", "contacts",
            "touching neighbours, walls included; -1 beyond the run's particle_count"},
};
inline constexpr std::size_t real_particle_field_count = particle_fields.size() - 1;

// /results/snapshots/<name> [run, snapshot] (only with protocol.snapshot_interval): where in
// its shear each snapshot of a run was taken; beside them the particle_fields above as
// [run, snapshot, particle].
inline constexpr std::array snapshot_times = {
    Dataset{"step", Type::int64, 0, -1, "1", "snapshot step",
            "steps since the start of the shear; -1 for a snapshot the run did not take"},
    Dataset{"strain", Type::float64, 0, nan, "1", "snapshot strain",
            "shear strain at the snapshot, the series' strain at the same step"},
    Dataset{"time", Type::float64, 0, nan, "s", "snapshot time", "step dt since the shear began"},
};

// The number of words of a flag_meanings text (codes 0 .. count - 1).
constexpr std::size_t flag_count(std::string_view meanings) {
  std::size_t count = 0;
  bool in_word = false;
  for (const char c : meanings) {
    if (c != ' ' && !in_word) ++count;
    in_word = c != ' ';
  }
  return count;
}

// The word of code `code` in a flag_meanings text; "" for a code beyond its words.
constexpr std::string_view flag_meaning(std::string_view meanings, std::size_t code) {
  std::size_t begin = 0;
  for (std::size_t k = 0; begin < meanings.size(); ++k) {
    while (begin < meanings.size() && meanings[begin] == ' ') ++begin;
    const std::size_t end = std::min(meanings.find(' ', begin), meanings.size());
    if (k == code) return meanings.substr(begin, end - begin);
    begin = end;
  }
  return {};
}

// The names of a table's datasets, in its order.
template <std::size_t N>
constexpr std::array<std::string_view, N> names_of(const std::array<Dataset, N>& table) {
  std::array<std::string_view, N> names{};
  for (std::size_t k = 0; k < N; ++k) names[k] = table[k].name;
  return names;
}

// The entry named `name` of `table`, or nullptr.
template <std::size_t N>
constexpr const Dataset* find(const std::array<Dataset, N>& table, std::string_view name) {
  for (const Dataset& dataset : table)
    if (dataset.name == name) return &dataset;
  return nullptr;
}

}  // namespace orowan::store_schema
