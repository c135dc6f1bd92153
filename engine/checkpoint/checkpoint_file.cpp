#include "engine/checkpoint/checkpoint_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include "engine/checkpoint/file_seal.hpp"
#include "engine/store/storage_fault.hpp"
#include "hdf5/dataset.hpp"
#include "hdf5/error.hpp"
#include "hdf5/file.hpp"

namespace orowan::engine {
namespace {

constexpr const char* format_name = "orowan-checkpoint";
constexpr std::int64_t format_version = 4;
// Earlier versions, read without a seal to verify (file_seal.hpp): 3 (before seals) and 2
// (before snapshots, read as holding none).
constexpr std::int64_t format_version_without_seal = 3;
constexpr std::int64_t format_version_without_snapshots = 2;
constexpr const char* snapshots_group = "snapshots";
constexpr const char* texts_group = "texts";  // kernel::Checkpoint::texts, as its attributes

// Makes `path` (a file or a directory) durable before it is relied upon.
void sync_to_disk(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

std::string snapshot_path(std::string_view name) {
  return fmt::format("{}/{}", snapshots_group, name);
}

// One field of every snapshot, back to back (each snapshot holds the run's particle_count).
template <class T>
std::vector<T> joined(const SnapshotSeries& snapshots, std::vector<T> ParticleState::*field) {
  std::vector<T> values;
  for (const ParticleState& state : snapshots.states) {
    values.insert(values.end(), (state.*field).begin(), (state.*field).end());
  }
  return values;
}

// The inverse of `joined`: `values` cut into the snapshots' equal shares.
template <class T>
void split(const std::vector<T>& values, std::vector<T> ParticleState::*field,
           SnapshotSeries& snapshots) {
  const std::size_t count = snapshots.states.size();
  const std::size_t particles = count == 0 ? 0 : values.size() / count;
  for (std::size_t s = 0; s < count; ++s) {
    const auto first = values.begin() + static_cast<std::ptrdiff_t>(s * particles);
    snapshots.states[s].*field =
        std::vector<T>(first, first + static_cast<std::ptrdiff_t>(particles));
  }
}

// The names of /snapshots/{step, strain, time}: the store's (store_schema::snapshot_times).
static_assert(store_schema::snapshot_times.size() == 3);
constexpr std::string_view step_name = store_schema::snapshot_times[0].name;
constexpr std::string_view strain_name = store_schema::snapshot_times[1].name;
constexpr std::string_view time_name = store_schema::snapshot_times[2].name;

void write_snapshots(const hdf5::File& file, const SnapshotSeries& snapshots) {
  if (snapshots.size() == 0) return;
  hdf5::write_vector<std::int64_t>(file, snapshot_path(step_name), snapshots.step);
  hdf5::write_vector<double>(file, snapshot_path(strain_name), snapshots.strain);
  hdf5::write_vector<double>(file, snapshot_path(time_name), snapshots.time);
  for (std::size_t k = 0; k < real_particle_fields.size(); ++k) {
    hdf5::write_vector<double>(file, snapshot_path(store_layout::particle_fields[k]),
                               joined(snapshots, real_particle_fields[k]));
  }
  hdf5::write_vector<std::int64_t>(file, snapshot_path(store_layout::contacts_field),
                                   joined(snapshots, &ParticleState::contacts));
}

SnapshotSeries read_snapshots(const hdf5::File& file) {
  SnapshotSeries snapshots;
  if (!hdf5::exists(file, snapshots_group)) return snapshots;
  snapshots.step = hdf5::read_vector<std::int64_t>(file, snapshot_path(step_name));
  snapshots.strain = hdf5::read_vector<double>(file, snapshot_path(strain_name));
  snapshots.time = hdf5::read_vector<double>(file, snapshot_path(time_name));
  snapshots.states.resize(snapshots.step.size());
  for (std::size_t k = 0; k < real_particle_fields.size(); ++k) {
    split(hdf5::read_vector<double>(file, snapshot_path(store_layout::particle_fields[k])),
          real_particle_fields[k], snapshots);
  }
  split(hdf5::read_vector<std::int64_t>(file, snapshot_path(store_layout::contacts_field)),
        &ParticleState::contacts, snapshots);
  return snapshots;
}

void write_contents(const std::string& path, const RunCheckpoint& checkpoint) {
  hdf5::File file = hdf5::File::create(path, hdf5::serial_file_access());
  hdf5::write_attribute(file, "format", std::string(format_name));
  hdf5::write_attribute(file, "format_version", format_version);
  hdf5::write_attribute(file, "run_id", checkpoint.run_id);
  hdf5::write_attribute(file, "wall_seconds", checkpoint.wall_seconds);
  hdf5::write_attribute(file, "restarts", checkpoint.restarts);
  for (const auto& [name, values] : checkpoint.state.reals) {
    hdf5::write_vector<double>(file, "reals/" + name, values);
  }
  for (const auto& [name, values] : checkpoint.state.integers) {
    hdf5::write_vector<std::int64_t>(file, "integers/" + name, values);
  }
  if (!checkpoint.state.texts.empty()) {
    const hdf5::Group texts = hdf5::Group::create(file, texts_group);
    for (const auto& [name, text] : checkpoint.state.texts) {
      hdf5::write_attribute(texts, name, text);
    }
  }
  for (std::size_t k = 0; k < observable_count; ++k) {
    hdf5::write_vector<double>(file, fmt::format("series/{}", store_layout::observables[k]),
                               checkpoint.series.columns[k]);
  }
  write_snapshots(file, checkpoint.snapshots);
  file.close();
}

// Bytes the file of `checkpoint` takes: its numbers and HDF5's metadata (under 1 kB per
// dataset).
std::uint64_t checkpoint_file_bytes(const RunCheckpoint& checkpoint) {
  std::uint64_t numbers = 0, datasets = 0;
  for (const auto& [name, values] : checkpoint.state.reals) numbers += values.size(), ++datasets;
  for (const auto& [name, values] : checkpoint.state.integers) numbers += values.size(), ++datasets;
  for (const auto& column : checkpoint.series.columns) numbers += column.size(), ++datasets;
  for (const ParticleState& state : checkpoint.snapshots.states) numbers += 6 * state.x.size() + 3;
  return 8 * numbers + 1024 * (datasets + 8) + 4096;
}

// The one line of a failed write: a StorageFault if the storage refused it, else the error.
[[noreturn]] void throw_write_failure(const std::string& path, const RunCheckpoint& checkpoint,
                                      const std::string& cause, int system_errno) {
  const bool relaxed = std::filesystem::path(path).parent_path().filename() == "relaxed";
  const std::string what = fmt::format(
      "the {} '{}' of run {}", relaxed ? "relaxed state" : "checkpoint", path, checkpoint.run_id);
  if (is_storage_errno(system_errno))
    throw storage_fault(what, path, checkpoint_file_bytes(checkpoint), cause);
  throw std::runtime_error(fmt::format("cannot write {}: {}", what, cause));
}

// Unique per process: two ranks may write the relaxed state of the same relaxation at once
// (both recomputing a damaged one), and must not write into one temporary file.
std::string temporary_path(const std::string& path) {
  return fmt::format("{}.{}.tmp", path, ::getpid());
}

// Names of the datasets in group `group` of `file`.
std::vector<std::string> member_names(const hdf5::File& file, const char* group) {
  std::vector<std::string> names;
  if (!hdf5::exists(file, group)) return names;
  const hdf5::Group members = hdf5::Group::open(file, group);
  // HDF5 1.10 API: H5Literate with H5L_info_t (H5Literate2 appeared in 1.12).
  const auto collect = [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
    static_cast<std::vector<std::string>*>(data)->push_back(name);
    return 0;
  };
  hdf5::check_status(H5Literate(members.id(), H5_INDEX_NAME, H5_ITER_INC, nullptr, collect, &names),
                     fmt::format("list '{}' of '{}'", group, file.file_path()));
  return names;
}

// The recorded series of the checkpoint. A column the file lacks (a checkpoint written before
// that observable was recorded) reads as NaN, i.e. not measured, as the reducer reads a store
// without it, with as many records as the columns the file holds.
RecordedSeries read_series(const hdf5::File& file) {
  RecordedSeries series;
  std::vector<bool> present(observable_count);
  std::size_t records = 0;
  for (std::size_t k = 0; k < observable_count; ++k) {
    const std::string path = fmt::format("series/{}", store_layout::observables[k]);
    present[k] = hdf5::exists(file, path);
    if (!present[k]) continue;
    series.columns[k] = hdf5::read_vector<double>(file, path);
    records = series.columns[k].size();
  }
  for (std::size_t k = 0; k < observable_count; ++k)
    if (!present[k]) series.columns[k].assign(records, std::nan(""));
  return series;
}

// Names of the attributes of group `group` of `file` (none if there is no such group).
std::vector<std::string> attribute_names(const hdf5::File& file, const char* group) {
  std::vector<std::string> names;
  if (!hdf5::exists(file, group)) return names;
  const hdf5::Group members = hdf5::Group::open(file, group);
  const auto collect = [](hid_t, const char* name, const H5A_info_t*, void* data) -> herr_t {
    static_cast<std::vector<std::string>*>(data)->push_back(name);
    return 0;
  };
  hdf5::check_status(
      H5Aiterate2(members.id(), H5_INDEX_NAME, H5_ITER_INC, nullptr, collect, &names),
      fmt::format("list the attributes of '{}' of '{}'", group, file.file_path()));
  return names;
}

void require(bool condition, const std::string& path, const std::string& what) {
  if (!condition) throw DamagedCheckpoint(fmt::format("'{}': {}", path, what));
}

// `sealed`: the file's seal was found intact (checked before HDF5 parses anything).
RunCheckpoint read_contents(const std::string& path, const std::string& expected_run_id,
                            bool sealed) {
  const hdf5::File file =
      hdf5::File::open(path, hdf5::File::Mode::read_only, hdf5::serial_file_access(false));
  const bool named = hdf5::has_attribute(file, "format") &&
                     hdf5::read_string_attribute(file, "format") == format_name;
  require(named, path, "not an orowan checkpoint (no format attribute)");
  const std::int64_t version = hdf5::read_integer_attribute(file, "format_version");
  require(version == format_version || version == format_version_without_seal ||
              version == format_version_without_snapshots,
          path, fmt::format("format_version {} is not one this build reads", version));
  require(version < format_version || sealed, path,
          "no seal at its end (cut short, or written by another program)");
  RunCheckpoint checkpoint;
  checkpoint.run_id = hdf5::read_string_attribute(file, "run_id");
  require(
      checkpoint.run_id == expected_run_id, path,
      fmt::format("the checkpoint of run {}, not of run {}", checkpoint.run_id, expected_run_id));
  checkpoint.wall_seconds = hdf5::read_real_attribute(file, "wall_seconds");
  checkpoint.restarts = hdf5::read_integer_attribute(file, "restarts");
  for (const std::string& name : member_names(file, "reals")) {
    checkpoint.state.reals[name] = hdf5::read_vector<double>(file, "reals/" + name);
  }
  for (const std::string& name : member_names(file, "integers")) {
    checkpoint.state.integers[name] = hdf5::read_vector<std::int64_t>(file, "integers/" + name);
  }
  if (hdf5::exists(file, texts_group)) {
    const hdf5::Group texts = hdf5::Group::open(file, texts_group);
    for (const std::string& name : attribute_names(file, texts_group)) {
      checkpoint.state.texts[name] = hdf5::read_string_attribute(texts, name);
    }
  }
  checkpoint.series = read_series(file);
  checkpoint.snapshots = read_snapshots(file);
  return checkpoint;
}

}  // namespace

std::string checkpoint_directory(const std::string& store_path) {
  return store_path + ".checkpoints";
}

std::string run_checkpoint_path(const std::string& directory, const std::string& run_id) {
  return (std::filesystem::path(directory) / (run_id + ".h5")).string();
}

std::string relaxed_state_path(const std::string& directory, const std::string& run_id) {
  return (std::filesystem::path(directory) / "relaxed" / (run_id + ".h5")).string();
}

void write_checkpoint_file(const std::string& path, const RunCheckpoint& checkpoint) {
  const std::filesystem::path target(path);
  const std::string temporary = temporary_path(path);
  // The directory may be removed between its creation and the rename (a user cleaning up
  // while the runs compute): ENOENT then means "create it again", not a storage fault. A
  // few attempts, since every one re-creates the directory before it writes.
  constexpr int attempts_when_the_directory_vanishes = 4;
  for (int attempt = 1;; ++attempt) {
    const bool last_attempt = attempt == attempts_when_the_directory_vanishes;
    try {
      std::filesystem::create_directories(target.parent_path());
      write_contents(temporary, checkpoint);
      seal_file(temporary);
      sync_to_disk(temporary);
      std::filesystem::rename(temporary, target);
      sync_to_disk(target.parent_path().string());
      return;
    } catch (const hdf5::Error& error) {
      remove_checkpoint_file(temporary);  // its space is what the other runs need now
      if (error.system_errno == ENOENT && !last_attempt) continue;
      throw_write_failure(path, checkpoint, error.what(), error.system_errno);
    } catch (const std::system_error& error) {  // std::filesystem::filesystem_error too
      remove_checkpoint_file(temporary);
      if (error.code().value() == ENOENT && !last_attempt) continue;
      throw_write_failure(path, checkpoint, error.code().message(), error.code().value());
    }
  }
}

std::optional<RunCheckpoint> read_checkpoint_file(const std::string& path,
                                                  const std::string& expected_run_id) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  try {
    std::string detail;
    const SealCheck seal = check_seal(path, detail);
    require(seal != SealCheck::broken, path, detail);
    return read_contents(path, expected_run_id, seal == SealCheck::intact);
  } catch (const std::system_error& error) {
    throw DamagedCheckpoint(fmt::format("'{}': {}", path, error.what()));
  } catch (const hdf5::Error& error) {
    throw DamagedCheckpoint(fmt::format("'{}': {}", path, error.what()));
  }
}

std::string move_aside(const std::string& path) {
  std::string aside = path + ".damaged";
  for (int n = 2; std::filesystem::exists(aside); ++n)
    aside = fmt::format("{}.damaged.{}", path, n);
  std::error_code gone;  // another rank, recomputing the same relaxed state, moved it first
  std::filesystem::rename(path, aside, gone);
  return aside;
}

void remove_checkpoint_file(const std::string& path) {
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
}

}  // namespace orowan::engine
