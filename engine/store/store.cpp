#include "engine/store/store.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "engine/campaign/cost_model.hpp"
#include "engine/campaign/run_identity.hpp"
#include "engine/checkpoint/checkpoint_file.hpp"
#include "engine/mpi/communicator.hpp"
#include "engine/store/campaign_attributes.hpp"
#include "engine/store/mpi_io_layer.hpp"
#include "engine/store/schema_dataset.hpp"
#include "engine/store/utc_time.hpp"
#include "hdf5/error.hpp"
#include "kernel/kernel_path.hpp"
#include "store/store_identity.hpp"
#include "support/build_info.hpp"

namespace orowan::engine {
namespace {

namespace layout = store_layout;

std::string hdf5_version() {
  unsigned major = 0, minor = 0, release = 0;
  H5get_libversion(&major, &minor, &release);
  return fmt::format("{}.{}.{}", major, minor, release);
}

// Attributes are metadata: every rank writes the same value (rank 0's).
void write_shared_attribute(MPI_Comm communicator, const hdf5::Object& object,
                            const std::string& name, std::string value) {
  mpi::broadcast(communicator, value);
  hdf5::write_attribute(object, name, value);
}

void require_store_format(const hdf5::File& file) {
  const bool tagged = hdf5::has_attribute(file, "format") &&
                      hdf5::read_string_attribute(file, "format") == layout::format_name;
  if (!tagged) {
    throw StoreError(
        fmt::format("'{}' is an HDF5 file but not an orowan store (no format = "
                    "\"{}\" attribute at /)",
                    file.file_path(), layout::format_name));
  }
  const std::int64_t version = hdf5::read_integer_attribute(file, "format_version");
  if (version != layout::format_version) {
    throw StoreError(
        fmt::format("'{}' is an orowan store of format version {}; this orowan "
                    "reads version {}",
                    file.file_path(), version, layout::format_version));
  }
}

// Advice to delete a file is given only for what is recognisably a store of ours: a file of
// another kind at a store path (a campaign YAML passed to `orowan status`, a CSV table) is named
// as such and left alone.
void require_store_file(const std::string& path) {
  const store_layout::StoreFileIdentity identity = store_layout::identify_store_file(path);
  switch (identity.kind) {
    case store_layout::StoreFileKind::store:
      return;
    case store_layout::StoreFileKind::missing:
      throw StoreError(fmt::format("{}: no such store", path));
    case store_layout::StoreFileKind::not_a_store:
      throw StoreError(fmt::format("{}: not an orowan store ({})", path, identity.reason));
    case store_layout::StoreFileKind::unreadable:
      break;
  }
  // An HDF5 signature that HDF5 cannot read: a store damaged after it was written (a new store
  // is renamed into place only once flushed), if the checkpoints of a campaign lie beside it.
  if (std::filesystem::is_directory(checkpoint_directory(path))) {
    throw StoreError(fmt::format(
        "{}: a damaged orowan store ({}). It cannot be read: delete it (and '{}/') and run "
        "the campaign again",
        path, identity.reason, checkpoint_directory(path)));
  }
  throw StoreError(fmt::format("{}: not readable as an orowan store ({})", path, identity.reason));
}

hdf5::File open_store_file(const std::string& path, hdf5::File::Mode mode,
                           const hdf5::PropertyList& access) {
  require_store_file(path);
  const hdf5::ErrorStackSilencer quiet;
  try {
    return hdf5::File::open(path, mode, access);
  } catch (const hdf5::Error& error) {
    throw StoreError(fmt::format("{}: cannot open the store ({})", path, error.what()));
  }
}

}  // namespace

std::size_t record_count(const PlannedRun& run) {
  if (run.kind != RunKind::shear || run.record_interval <= 0) return 0;
  return static_cast<std::size_t>(run.steps / run.record_interval);
}

std::size_t snapshot_count(const PlannedRun& run) {
  if (run.kind != RunKind::shear) return 0;
  return planned_snapshot_count(run.snapshot_interval, run.steps);
}

StoreShape store_shape(const RunPlan& plan) {
  StoreShape shape{.relaxations = plan.relaxation_count, .shear_runs = plan.shear_count()};
  for (const PlannedRun& run : plan.runs) {
    shape.records = std::max(shape.records, record_count(run));
    shape.snapshots = std::max(shape.snapshots, snapshot_count(run));
    shape.max_particles =
        std::max(shape.max_particles, particle_count(run.scene.shape, run.scene.material));
  }
  return shape;
}

Store Store::create(MPI_Comm communicator, const std::string& path, const Campaign& campaign,
                    const RunPlan& plan) {
  int rank = 0;
  MPI_Comm_rank(communicator, &rank);
  Store store;
  store.file_ = hdf5::File::create(path, hdf5::mpi_file_access(communicator));
  store.shape_ = store_shape(plan);
  const hdf5::File& file = store.file_;

  hdf5::write_attribute(file, "format", std::string(layout::format_name));
  hdf5::write_attribute(file, "format_version", layout::format_version);
  hdf5::write_attribute(file, "campaign_name", campaign.name);
  hdf5::write_attribute(file, "campaign_hash", engine::campaign_hash(campaign));
  const hdf5::Dataset yaml =
      hdf5::create_string_scalar(file, layout::campaign_yaml, campaign.source_text.size());
  write_schema_attributes(yaml, store_schema::campaign_yaml);
  write_campaign_attributes(hdf5::Group::open(file, layout::campaign), campaign);

  const hdf5::Group provenance = hdf5::Group::create(file, layout::provenance);
  hdf5::write_attribute(provenance, "program_version", std::string(OROWAN_VERSION));
  hdf5::write_attribute(provenance, layout::git_commit_attribute, std::string(OROWAN_GIT_COMMIT));
  hdf5::write_attribute(provenance, "build_type", std::string(OROWAN_BUILD_TYPE));
  hdf5::write_attribute(provenance, "compiler", std::string(OROWAN_COMPILER));
  // Every rank runs the campaign's path (kernel_path_provenance.hpp): the same value everywhere.
  hdf5::write_attribute(provenance, layout::kernel_path_attribute,
                        kernel::kernel_path_name(kernel::active_kernel_path()));
  hdf5::write_attribute(provenance, "hdf5_version", hdf5_version());
  write_shared_attribute(communicator, provenance, "mpi_library", mpi_library_version());
  write_shared_attribute(communicator, provenance, "mpi_io_layer", engine::mpi_io_layer());
  write_shared_attribute(communicator, provenance, "created_utc", utc_now());
  write_shared_attribute(communicator, provenance, "created_on_host", mpi::processor_name());
  int ranks = 1;
  MPI_Comm_size(communicator, &ranks);
  hdf5::write_attribute(provenance, "created_with_ranks", std::int64_t{ranks});

  const StoreShape& shape = store.shape_;
  store.runs_ = RunTable::create(file, shape.runs());
  store.series_ = SeriesTable::create(file, shape.shear_runs, shape.records);
  store.relaxed_ =
      StateTable::create(file, layout::relaxed, shape.relaxations, shape.max_particles);
  store.final_ =
      StateTable::create(file, layout::final_state, shape.shear_runs, shape.max_particles);
  // Created only when asked for, so that stores without snapshots keep their layout.
  if (shape.snapshots > 0) {
    store.snapshots_ =
        SnapshotTable::create(file, shape.shear_runs, shape.snapshots, shape.max_particles);
  }
  if (rank == 0) {
    yaml.write_string(campaign.source_text);
    store.runs_->write_parameters(plan);
    SeriesTable::write_scales(file, shape.relaxations);
    StateTable::write_scales(file, layout::relaxed, 0);
    StateTable::write_scales(file, layout::final_state, shape.relaxations);
    if (store.snapshots_) SnapshotTable::write_scales(file, shape.relaxations);
  }
  store.flush();
  return store;
}

Store Store::open(MPI_Comm communicator, const std::string& path) {
  Store store;
  store.file_ =
      open_store_file(path, hdf5::File::Mode::read_write, hdf5::mpi_file_access(communicator));
  require_store_format(store.file_);
  store.open_tables();
  return store;
}

Store Store::open_serial(const std::string& path, hdf5::File::Mode mode) {
  Store store;
  store.file_ = open_store_file(path, mode, hdf5::serial_file_access(/*file_locking=*/false));
  require_store_format(store.file_);
  store.open_tables();
  return store;
}

void Store::open_tables() {
  runs_ = RunTable::open(file_);
  series_ = SeriesTable::open(file_);
  relaxed_ = StateTable::open(file_, layout::relaxed);
  final_ = StateTable::open(file_, layout::final_state);
  if (SnapshotTable::exists(file_)) snapshots_ = SnapshotTable::open(file_);
  const hdf5::Dataset relaxed_x = hdf5::Dataset::open(file_, std::string(layout::relaxed) + "/x");
  const hdf5::Dataset strain = hdf5::Dataset::open(file_, std::string(layout::series) + "/strain");
  shape_ = StoreShape{.relaxations = static_cast<std::size_t>(relaxed_x.row_count()),
                      .shear_runs = static_cast<std::size_t>(strain.row_count()),
                      .records = series_->record_capacity(),
                      .max_particles = relaxed_->particle_capacity(),
                      .snapshots = snapshots_ ? snapshots_->snapshot_capacity() : 0};
}

Store::~Store() {
  snapshots_.reset();
  final_.reset();
  relaxed_.reset();
  series_.reset();
  runs_.reset();
}

void Store::close() {
  snapshots_.reset();
  final_.reset();
  relaxed_.reset();
  series_.reset();
  runs_.reset();
  file_.close();
}

std::string Store::campaign_name() const {
  return hdf5::read_string_attribute(file_, "campaign_name");
}

std::string Store::campaign_hash() const {
  return hdf5::read_string_attribute(file_, "campaign_hash");
}

std::string Store::campaign_yaml() const {
  return hdf5::Dataset::open(file_, layout::campaign_yaml).read_string();
}

std::string Store::mpi_io_layer() const {
  return hdf5::read_string_attribute(hdf5::Group::open(file_, layout::provenance), "mpi_io_layer");
}

}  // namespace orowan::engine
