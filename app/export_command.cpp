// `orowan export STORE --run ID [--state relaxed|final] [--snapshot K | --all-snapshots]
//  --format xyz|lammps-dump -o FILE`:
// one run's stored particle state as a text file for OVITO, ASE or LAMMPS (particle_formats.hpp).
//
// A relaxation's state is /results/relaxed (the state it ended in); a shear run's is
// /results/final (its last configuration; of a failed run, its state at failure), or with
// --state relaxed the relaxed state it started from. In a store with snapshots
// (protocol.snapshot_interval), --snapshot K exports a shear run's K-th snapshot (0-based; a
// negative K is the final configuration, as without the option), and --all-snapshots every
// snapshot as one multi-frame file (a trajectory in OVITO, ase.io.read(..., index=":")).

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>

#include "app/commands.hpp"
#include "app/particle_formats.hpp"
#include "engine/store/store.hpp"
#include "hdf5/dataset.hpp"
#include "store/store_layout.hpp"

namespace orowan::app {
namespace {

struct ExportOptions {
  std::string store_path;
  std::string run_id;
  std::string state;  // "" (the run's own), "relaxed" or "final"
  std::string format = "xyz";
  std::string output_path;
  long snapshot = -1;  // the snapshot to export; negative: the state named by `state`
  bool all_snapshots = false;
};

template <class T>
T run_value(const hdf5::File& file, const char* column, std::size_t row) {
  return hdf5::read_vector<T>(file, fmt::format("{}/{}", store_layout::runs, column)).at(row);
}

// The particle diameter d [m]: the campaign's material, or b / (1 - alpha) in stores written
// before /campaign held it.
double diameter(const hdf5::File& file, std::size_t row) {
  const hdf5::Group campaign = hdf5::Group::open(file, store_layout::campaign);
  if (hdf5::has_attribute(campaign, store_layout::campaign_attribute::diameter))
    return hdf5::read_real_attribute(campaign, store_layout::campaign_attribute::diameter);
  return run_value<double>(file, "b", row) / (1.0 - run_value<double>(file, "alpha", row));
}

// The run table row of the run to export.
std::size_t run_row(const engine::Store& store, const ExportOptions& options) {
  const std::vector<std::string> ids = store.runs().ids();
  const auto found = std::find(ids.begin(), ids.end(), options.run_id);
  if (found == ids.end())
    throw std::invalid_argument(
        fmt::format("{}: no run with id '{}' (`orowan status {}` lists them)", options.store_path,
                    options.run_id, options.store_path));
  return static_cast<std::size_t>(found - ids.begin());
}

// A frame of run `row` without its state: the cell, the walls, the run.
ParticleFrame frame_of_run(const hdf5::File& file, std::size_t row, const std::string& run_id) {
  ParticleFrame frame;
  const auto cells_x = static_cast<std::size_t>(run_value<std::int64_t>(file, "N_x", row));
  frame.bottom_wall_count = cells_x;
  frame.top_wall_count = cells_x + 1;
  frame.length = run_value<double>(file, "L", row);
  frame.height = run_value<double>(file, "H", row);
  frame.diameter = diameter(file, row);
  frame.time_step = run_value<double>(file, "time_step", row);
  frame.run_id = run_id;
  return frame;
}

// The snapshots of a shear run (all of them, or only the `options.snapshot`-th) as frames.
std::vector<ParticleFrame> read_snapshot_frames(const engine::Store& store, std::size_t row,
                                                const ExportOptions& options) {
  const hdf5::File& file = store.file();
  if (run_value<std::int8_t>(file, "kind", row) !=
      static_cast<std::int8_t>(store_layout::RunKind::shear))
    throw std::invalid_argument(
        fmt::format("run {} is a relaxation: only shear runs take snapshots", options.run_id));
  if (!store.has_snapshots())
    throw std::invalid_argument(fmt::format(
        "{}: the store holds no snapshots (its campaign has no protocol.snapshot_interval)",
        options.store_path));
  const std::size_t shear_row = row - store.shape().relaxations;
  const auto particles =
      static_cast<std::size_t>(run_value<std::int64_t>(file, "particle_count", row));
  const engine::SnapshotSeries snapshots = store.snapshots().read(shear_row, particles);
  // A run's snapshots are stored when it ends: one still pending or running has none yet.
  if (snapshots.size() == 0)
    throw std::invalid_argument(fmt::format(
        "run {} has 0 snapshots (they are stored when the run ends; `orowan status {}` shows "
        "its state)",
        options.run_id, options.store_path));
  if (!options.all_snapshots && static_cast<std::size_t>(options.snapshot) >= snapshots.size())
    throw std::invalid_argument(
        fmt::format("run {} has {} snapshot{}: --snapshot {} is out of range (0 ... {})",
                    options.run_id, snapshots.size(), snapshots.size() == 1 ? "" : "s",
                    options.snapshot, snapshots.size() - 1));
  const std::size_t first = options.all_snapshots ? 0 : static_cast<std::size_t>(options.snapshot);
  const std::size_t end = options.all_snapshots ? snapshots.size() : first + 1;
  std::vector<ParticleFrame> frames;
  for (std::size_t k = first; k < end; ++k) {
    ParticleFrame frame = frame_of_run(file, row, options.run_id);
    frame.state = snapshots.states[k];
    frame.step = static_cast<long>(snapshots.step[k]);
    frame.state_name = fmt::format("snapshot_{}", k);
    frame.strain = snapshots.strain[k];
    frames.push_back(std::move(frame));
  }
  return frames;
}

std::vector<ParticleFrame> read_frames(const ExportOptions& options) {
  const engine::Store store = engine::Store::open_serial(options.store_path);
  const hdf5::File& file = store.file();
  const std::size_t row = run_row(store, options);
  if (options.all_snapshots || options.snapshot >= 0)
    return read_snapshot_frames(store, row, options);
  const std::vector<std::string> ids = store.runs().ids();
  const bool shear = run_value<std::int8_t>(file, "kind", row) ==
                     static_cast<std::int8_t>(store_layout::RunKind::shear);
  const std::string state = options.state.empty() ? (shear ? "final" : "relaxed") : options.state;
  if (!shear && state == "final")
    throw std::invalid_argument(fmt::format(
        "run {} is a relaxation: it has a relaxed state, no final one", options.run_id));
  // The row whose state is exported: a shear run's relaxed state is its relaxation's.
  const std::size_t state_run =
      state == "relaxed"
          ? static_cast<std::size_t>(run_value<std::int64_t>(file, "relaxation_index", row))
          : row;
  const auto status =
      static_cast<engine::RunStatus>(run_value<std::int8_t>(file, "status", state_run));
  if (status != engine::RunStatus::done && status != engine::RunStatus::failed)
    throw std::invalid_argument(
        fmt::format("run {} has not ended: its {} state is not stored yet", ids[state_run], state));

  ParticleFrame frame = frame_of_run(file, row, ids[state_run]);
  const auto particles =
      static_cast<std::size_t>(run_value<std::int64_t>(file, "particle_count", state_run));
  frame.state = state == "relaxed"
                    ? store.relaxed().read(state_run, particles)
                    : store.final_states().read(state_run - store.shape().relaxations, particles);
  frame.step = static_cast<long>(run_value<std::int64_t>(file, "steps_done", state_run));
  frame.time_step = run_value<double>(file, "time_step", state_run);
  frame.state_name = state;
  return {frame};
}

int export_state(const ExportOptions& options) {
  const std::vector<ParticleFrame> frames = read_frames(options);
  std::ofstream out(options.output_path);
  if (!out) throw std::runtime_error(fmt::format("cannot write '{}'", options.output_path));
  // Both formats hold a trajectory as frames one after the other.
  for (const ParticleFrame& frame : frames) {
    if (options.format == "xyz")
      write_extended_xyz(out, frame);
    else
      write_lammps_dump(out, frame);
  }
  out.close();
  if (!out) throw std::runtime_error(fmt::format("cannot write '{}'", options.output_path));
  const ParticleFrame& first = frames.front();
  if (frames.size() == 1) {
    spdlog::info("{} state of run {} ({} particles, step {}) written to {}", first.state_name,
                 first.run_id, first.state.size(), first.step, options.output_path);
  } else {
    spdlog::info("{} snapshots of run {} ({} particles, steps {} ... {}) written to {}",
                 frames.size(), first.run_id, first.state.size(), first.step, frames.back().step,
                 options.output_path);
  }
  return done;
}

}  // namespace

void add_export_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<ExportOptions>();
  CLI::App* command = app.add_subcommand(
      "export",
      "One run's stored particle state as extended XYZ (OVITO, ASE) or a LAMMPS text dump");
  command->add_option("store", options->store_path, "the campaign's HDF5 store")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--run", options->run_id, "the run's id (16 hex digits, orowan status)")
      ->required();
  CLI::Option* state = command->add_option(
      "--state", options->state,
      "relaxed or final (default: final for a shear run, relaxed for a relaxation)");
  state->check(CLI::IsMember({"relaxed", "final"}));
  CLI::Option* snapshot = command->add_option(
      "--snapshot", options->snapshot,
      "a shear run's K-th snapshot (0-based; negative: the final configuration)");
  CLI::Option* all_snapshots =
      command->add_flag("--all_snapshots,--all-snapshots", options->all_snapshots,
                        "every snapshot of a shear run, one frame each (a trajectory)");
  snapshot->excludes(state)->excludes(all_snapshots);
  all_snapshots->excludes(state);
  command->add_option("--format", options->format, "xyz (extended XYZ) or lammps-dump")
      ->check(CLI::IsMember({"xyz", "lammps-dump"}))
      ->capture_default_str();
  command->add_option("-o,--output", options->output_path, "the file to write")->required();
  command->callback([options, &exit_code] {
    try {
      exit_code = export_state(*options);
    } catch (const engine::StoreError& error) {
      spdlog::error("{}", error.what());
      exit_code = bad_input;
    } catch (const std::invalid_argument& error) {
      spdlog::error("{}", error.what());
      exit_code = bad_input;
    }
  });
}

}  // namespace orowan::app
