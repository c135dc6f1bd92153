#include "engine/store/run_table.hpp"

#include <array>
#include <cmath>
#include <string>

#include "engine/campaign/cost_model.hpp"
#include "engine/campaign/dislocation_speeds.hpp"
#include "engine/store/schema_dataset.hpp"
#include "kernel/bicrystal.hpp"

namespace orowan::engine {
namespace {

namespace layout = store_layout;
using hdf5::Dataset;

constexpr const char* integer_parameters[] = {
    "relaxation_index", "N_x", "N_y", "N", "particle_count", "steps", "record_interval"};
constexpr const char* real_parameters[] = {
    "alpha", "shear_rate", "friction", "restitution", "time_step", "L", "H", "b", "v_d", "v_s"};

// Every parameter written by name below is a column of the schema.
template <std::size_t N>
constexpr bool in_schema(const char* const (&names)[N]) {
  for (const char* name : names)
    if (store_schema::find(store_schema::run_parameters, name) == nullptr) return false;
  return true;
}
static_assert(in_schema(integer_parameters) && in_schema(real_parameters));

// The plan's run kinds are written as the store's codes (kind's flag_meanings).
static_assert(static_cast<std::int8_t>(RunKind::relaxation) ==
                  static_cast<std::int8_t>(layout::RunKind::relaxation) &&
              static_cast<std::int8_t>(RunKind::shear) ==
                  static_cast<std::int8_t>(layout::RunKind::shear));

// The phase columns follow the kernel's phases, in its order.
constexpr bool phase_columns_follow_the_kernel() {
  for (std::size_t k = 0; k < kernel::step_phase_count; ++k) {
    const std::string_view column = store_schema::provenance_phase_seconds[k].name;
    if (column != std::string("seconds_") + std::string(kernel::step_phase_keys[k])) return false;
  }
  return store_schema::provenance_phase_seconds.size() == kernel::step_phase_count;
}
static_assert(phase_columns_follow_the_kernel());

template <class T>
void write_one(const Dataset& column, std::size_t row, T value) {
  column.write_rows<T>(row, std::span<const T>(&value, 1));
}

void write_text(const Dataset& column, std::size_t row, const std::string& text) {
  column.write_strings(row, {text});
}

// Every column of `first` and `second` in `group`, each with `rows` rows, and the dimension
// scale `run` (the row index) attached to them.
template <std::size_t N, std::size_t M>
void create_table(const hdf5::Group& group, const std::array<store_schema::Dataset, N>& first,
                  const std::array<store_schema::Dataset, M>& second, std::size_t rows) {
  const Dataset scale = create_dimension_scale(group, store_schema::run_scale, rows);
  const auto create = [&](const store_schema::Dataset& entry) {
    hdf5::attach_dimension_scale(create_schema_dataset(group, entry, {rows}), scale, 0);
  };
  for (const store_schema::Dataset& entry : first) create(entry);
  for (const store_schema::Dataset& entry : second) create(entry);
}

}  // namespace

RunTable RunTable::create(const hdf5::Object& file, std::size_t run_count) {
  return RunTable(file, true, run_count);
}

RunTable RunTable::open(const hdf5::Object& file) {
  return RunTable(file, false, 0);
}

RunTable::RunTable(const hdf5::Object& file, bool create, std::size_t rows) {
  if (create) {
    const hdf5::Group runs = hdf5::Group::create(file, layout::runs);
    const hdf5::Group provenance = hdf5::Group::create(file, layout::provenance_runs);
    create_table(runs, store_schema::run_parameters, store_schema::run_state, rows);
    create_table(provenance, store_schema::provenance_runs, store_schema::provenance_phase_seconds,
                 rows);
  }
  runs_ = hdf5::Group::open(file, layout::runs);
  provenance_ = hdf5::Group::open(file, layout::provenance_runs);
  status_ = Dataset::open(runs_, "status");
  steps_done_ = Dataset::open(runs_, "steps_done");
  failure_step_ = Dataset::open(runs_, "failure_step");
  failure_reason_ = Dataset::open(runs_, "failure_reason");
  stop_reason_ = Dataset::open(runs_, "stop_reason");
  series_length_ = Dataset::open(runs_, "series_length");
  has_stop_columns_ = hdf5::exists(runs_, "stop_relative_error");
  if (has_stop_columns_) {
    stop_strain_ = Dataset::open(runs_, "stop_strain");
    stop_mu_b_ = Dataset::open(runs_, "stop_mu_b");
    stop_relative_error_ = Dataset::open(runs_, "stop_relative_error");
  }
  host_ = Dataset::open(provenance_, "host");
  rank_ = Dataset::open(provenance_, "rank");
  wall_seconds_ = Dataset::open(provenance_, "wall_seconds");
  speed_ = Dataset::open(provenance_, "particle_steps_per_second");
  finished_utc_ = Dataset::open(provenance_, "finished_utc");
  restarts_ = Dataset::open(provenance_, "restarts");
  has_phase_columns_ = hdf5::exists(provenance_, store_schema::provenance_phase_seconds[0].name);
  if (has_phase_columns_) {
    for (std::size_t k = 0; k < kernel::step_phase_count; ++k) {
      phase_seconds_[k] =
          Dataset::open(provenance_, std::string(store_schema::provenance_phase_seconds[k].name));
    }
  }
}

void RunTable::write_parameters(const RunPlan& plan) const {
  const std::size_t rows = plan.runs.size();
  std::vector<std::string> ids(rows);
  std::vector<std::int8_t> kinds(rows);
  std::vector<std::vector<std::int64_t>> integers(std::size(integer_parameters),
                                                  std::vector<std::int64_t>(rows));
  std::vector<std::vector<double>> reals(std::size(real_parameters), std::vector<double>(rows));
  std::vector<double> estimated(rows);
  std::vector<std::int64_t> shear_rows(rows, -1);
  for (std::size_t r = 0; r < rows; ++r) {
    const PlannedRun& run = plan.runs[r];
    const kernel::Scene& scene = run.scene;
    const kernel::BicrystalGeometry geometry =
        kernel::bicrystal_geometry(scene.shape, scene.material);
    const bool shear = run.kind == RunKind::shear;
    const double shear_rate = shear ? run.shear.shear_rate : 0.0;
    ids[r] = run.id;
    kinds[r] = static_cast<std::int8_t>(run.kind);
    const std::int64_t integer_values[] = {
        static_cast<std::int64_t>(run.relaxation_index),
        scene.shape.cells_x,
        scene.shape.rows,
        static_cast<std::int64_t>(geometry.mobile_count),
        static_cast<std::int64_t>(particle_count(scene.shape, scene.material)),
        run.steps,
        run.record_interval};
    const double real_values[] = {scene.shape.alpha,
                                  shear_rate,
                                  shear ? run.shear.friction : 0.0,
                                  scene.restitution,
                                  scene.time_step,
                                  geometry.box.length,
                                  geometry.box.height,
                                  geometry.lattice_spacing,
                                  dislocation_speed(geometry, shear_rate),
                                  sound_speed(scene.material, scene.shape.alpha)};
    for (std::size_t k = 0; k < integers.size(); ++k) integers[k][r] = integer_values[k];
    for (std::size_t k = 0; k < reals.size(); ++k) reals[k][r] = real_values[k];
    estimated[r] = run.estimated_cost;
    if (shear) shear_rows[r] = static_cast<std::int64_t>(r - plan.relaxation_count);
  }
  Dataset::open(runs_, "id").write_strings(0, ids);
  Dataset::open(runs_, "kind").write<std::int8_t>(kinds);
  for (std::size_t k = 0; k < integers.size(); ++k) {
    Dataset::open(runs_, integer_parameters[k]).write<std::int64_t>(integers[k]);
  }
  for (std::size_t k = 0; k < reals.size(); ++k) {
    Dataset::open(runs_, real_parameters[k]).write<double>(reals[k]);
  }
  Dataset::open(runs_, "shear_row").write<std::int64_t>(shear_rows);
  Dataset::open(provenance_, "estimated_core_seconds").write<double>(estimated);
  for (const hdf5::Group* group : {&runs_, &provenance_}) {
    write_scale_values(Dataset::open(*group, std::string(store_schema::run_dimension)), 0);
  }
  // The state columns start as RunRecord{} (pending) through their fill values.
}

void RunTable::write_record(std::size_t row, const RunRecord& record) const {
  write_one(status_, row, static_cast<std::int8_t>(record.status));
  write_one(steps_done_, row, record.steps_done);
  write_one(failure_step_, row, record.failure_step);
  write_text(failure_reason_, row, record.failure_reason);
  write_text(stop_reason_, row, record.stop_reason);
  write_one(series_length_, row, record.series_length);
  if (has_stop_columns_) {
    write_one(stop_strain_, row, record.stop_strain);
    write_one(stop_mu_b_, row, record.stop_mu_b);
    write_one(stop_relative_error_, row, record.stop_relative_error);
  }
}

void RunTable::write_provenance(std::size_t row, const ProvenanceRecord& record) const {
  write_text(host_, row, record.host);
  write_one(rank_, row, record.rank);
  write_one(wall_seconds_, row, record.wall_seconds);
  write_one(speed_, row, record.particle_steps_per_second);
  write_text(finished_utc_, row, record.finished_utc);
  write_one(restarts_, row, record.restarts);
  if (has_phase_columns_) {
    for (std::size_t k = 0; k < kernel::step_phase_count; ++k)
      write_one(phase_seconds_[k], row, record.phase_seconds[k]);
  }
}

std::vector<std::string> RunTable::ids() const {
  return Dataset::open(runs_, "id").read_strings();
}

std::vector<std::int64_t> RunTable::planned_steps() const {
  return Dataset::open(runs_, "steps").read<std::int64_t>();
}

std::vector<RunRecord> RunTable::records() const {
  const auto status = status_.read<std::int8_t>();
  const auto steps_done = steps_done_.read<std::int64_t>();
  const auto failure_step = failure_step_.read<std::int64_t>();
  const auto failure_reason = failure_reason_.read_strings();
  const auto stop_reason = stop_reason_.read_strings();
  const auto series_length = series_length_.read<std::int64_t>();
  const std::vector<double> unknown(status.size(), NAN);
  const auto stop_strain = has_stop_columns_ ? stop_strain_.read<double>() : unknown;
  const auto stop_mu_b = has_stop_columns_ ? stop_mu_b_.read<double>() : unknown;
  const auto stop_relative_error =
      has_stop_columns_ ? stop_relative_error_.read<double>() : unknown;
  std::vector<RunRecord> records(status.size());
  for (std::size_t r = 0; r < records.size(); ++r) {
    records[r] = RunRecord{.status = static_cast<RunStatus>(status[r]),
                           .steps_done = steps_done[r],
                           .failure_step = failure_step[r],
                           .failure_reason = failure_reason[r],
                           .stop_reason = stop_reason[r],
                           .series_length = series_length[r],
                           .stop_strain = stop_strain[r],
                           .stop_mu_b = stop_mu_b[r],
                           .stop_relative_error = stop_relative_error[r]};
  }
  return records;
}

std::vector<ProvenanceRecord> RunTable::provenance() const {
  const auto host = host_.read_strings();
  const auto rank = rank_.read<std::int64_t>();
  const auto wall_seconds = wall_seconds_.read<double>();
  const auto speed = speed_.read<double>();
  const auto finished_utc = finished_utc_.read_strings();
  const auto restarts = restarts_.read<std::int64_t>();
  std::array<std::vector<double>, kernel::step_phase_count> phase_seconds;
  for (std::size_t k = 0; k < kernel::step_phase_count; ++k) {
    phase_seconds[k] = has_phase_columns_ ? phase_seconds_[k].read<double>()
                                          : std::vector<double>(host.size(), NAN);
  }
  std::vector<ProvenanceRecord> records(host.size());
  for (std::size_t r = 0; r < records.size(); ++r) {
    records[r] = ProvenanceRecord{.host = host[r],
                                  .rank = rank[r],
                                  .wall_seconds = wall_seconds[r],
                                  .particle_steps_per_second = speed[r],
                                  .finished_utc = finished_utc[r],
                                  .restarts = restarts[r]};
    for (std::size_t k = 0; k < kernel::step_phase_count; ++k)
      records[r].phase_seconds[k] = phase_seconds[k][r];
  }
  return records;
}

}  // namespace orowan::engine
