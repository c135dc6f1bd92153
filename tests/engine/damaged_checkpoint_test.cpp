// Damaged checkpoint files (engine/checkpoint/checkpoint_file.hpp): a file cut short or with
// flipped bytes is told from a good one when it is read (DamagedCheckpoint, naming the file),
// and a run whose checkpoint or relaxed state is damaged moves the file aside, starts again from
// its last good state and ends bit-identical to a run that never met the damage
// (engine/farm/run_executor.hpp). The space check's checkpoint size bounds the real files.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "engine/campaign/campaign.hpp"
#include "engine/campaign/run_plan.hpp"
#include "engine/checkpoint/checkpoint_file.hpp"
#include "engine/checkpoint/space_needed.hpp"
#include "engine/farm/run_executor.hpp"
#include "hdf5/error.hpp"
#include "tiny_campaign_text.hpp"

namespace orowan::engine {
namespace {

namespace fs = std::filesystem;

std::vector<char> bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::string& path, const std::vector<char>& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), bytes.size());
}

void truncate_to_half(const std::string& path) {
  std::vector<char> bytes = bytes_of(path);
  bytes.resize(bytes.size() / 2);
  write_bytes(path, bytes);
}

void flip_bytes(const std::string& path, std::size_t at, std::size_t count = 8) {
  std::vector<char> bytes = bytes_of(path);
  for (std::size_t i = at; i < std::min(at + count, bytes.size()); ++i) bytes[i] = ~bytes[i];
  write_bytes(path, bytes);
}

class DamagedCheckpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    hdf5::disable_automatic_error_printing();
    root_ = fs::temp_directory_path() / ("orowan_damage_test_" + std::to_string(::getpid()));
    fs::create_directories(root_);
    // A frictional shear run of relaxation 0 and its undamaged result.
    while (plan_.runs[shear_].shear.friction == 0.0 || plan_.runs[shear_].relaxation_index != 0)
      ++shear_;
    ASSERT_EQ(execute_run(plan_, 0, directory("straight"), {}).outcome, RunOutcome::completed);
    straight_ = execute_run(plan_, shear_, directory("straight"), {});
    ASSERT_EQ(straight_.outcome, RunOutcome::completed);
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string directory(const char* name) const { return (root_ / name).string(); }
  std::string relaxed_state(const char* name) const {
    return relaxed_state_path(directory(name), plan_.runs[0].id);
  }

  void expect_same_as_straight(const ExecutedRun& run) const {
    ASSERT_EQ(run.outcome, RunOutcome::completed);
    for (std::size_t k = 0; k < observable_count; ++k)
      EXPECT_EQ(run.series.columns[k], straight_.series.columns[k]) << k;
    EXPECT_EQ(run.state.x, straight_.state.x);
    EXPECT_EQ(run.state.vx, straight_.state.vx);
    EXPECT_EQ(run.state.omega, straight_.state.omega);
  }

  const Campaign campaign_ = parse_campaign(testing::tiny_campaign_yaml(), "tiny.yaml");
  const RunPlan plan_ = plan_runs(campaign_);
  std::size_t shear_ = plan_.relaxation_count;
  ExecutedRun straight_;
  fs::path root_;
};

TEST_F(DamagedCheckpointTest, TruncatedAndFlippedFilesAreToldWhenRead) {
  const std::string good = relaxed_state("straight");
  const std::string id = plan_.runs[0].id;
  ASSERT_TRUE(read_checkpoint_file(good, id).has_value());
  const std::size_t size = fs::file_size(good);

  const std::string cut = directory("cut.h5");
  fs::copy_file(good, cut);
  truncate_to_half(cut);
  try {
    read_checkpoint_file(cut, id);
    FAIL() << "a truncated file must not read";
  } catch (const DamagedCheckpoint& damage) {
    EXPECT_NE(std::string(damage.what()).find(cut), std::string::npos) << damage.what();
    EXPECT_EQ(std::string(damage.what()).find('\n'), std::string::npos) << "one line";
  }
  EXPECT_THROW(read_checkpoint_file(good, "0123456789abcdef"), DamagedCheckpoint);

  // Bytes flipped anywhere, in the numbers or in HDF5's metadata (where a damaged link heap can
  // crash HDF5 1.10): the seal tells before HDF5 reads a byte.
  for (std::size_t at = 0; at < size; at += size / 41) {
    const std::string flipped = directory("flipped.h5");
    fs::copy_file(good, flipped, fs::copy_options::overwrite_existing);
    flip_bytes(flipped, at);
    EXPECT_THROW(read_checkpoint_file(flipped, id), DamagedCheckpoint) << "flip at byte " << at;
  }
}

TEST_F(DamagedCheckpointTest, DamagedRelaxedStateIsMovedAsideAndRecomputed) {
  const std::string checkpoints = directory("damaged_relaxed");
  ASSERT_EQ(execute_run(plan_, 0, checkpoints, {}).outcome, RunOutcome::completed);
  const std::string relaxed = relaxed_state("damaged_relaxed");
  flip_bytes(relaxed, fs::file_size(relaxed) / 2);
  expect_same_as_straight(execute_run(plan_, shear_, checkpoints, {}));
  EXPECT_TRUE(fs::exists(relaxed + ".damaged")) << "kept for a look";
  const std::string id = plan_.runs[0].id;
  EXPECT_EQ(read_checkpoint_file(relaxed, id)->state.reals,
            read_checkpoint_file(relaxed_state("straight"), id)->state.reals)
      << "recomputed and stored";

  // Each run starts from the relaxed state: without the periodic checkpoints it left.
  const std::string run_checkpoint = run_checkpoint_path(checkpoints, plan_.runs[shear_].id);
  fs::remove(run_checkpoint);
  truncate_to_half(relaxed);
  expect_same_as_straight(execute_run(plan_, shear_, checkpoints, {}));
  EXPECT_TRUE(fs::exists(relaxed + ".damaged.2"));

  fs::remove(run_checkpoint);
  fs::remove(relaxed);  // the checkpoint directory lost
  expect_same_as_straight(execute_run(plan_, shear_, checkpoints, {}));
  EXPECT_TRUE(fs::exists(relaxed));
}

TEST_F(DamagedCheckpointTest, DamagedRunCheckpointRestartsFromTheRelaxedState) {
  const std::string checkpoints = directory("damaged_run");
  ASSERT_EQ(execute_run(plan_, 0, checkpoints, {}).outcome, RunOutcome::completed);
  RunHooks stop_at_400;
  auto steps = std::make_shared<long>(0);
  stop_at_400.stop_requested = [steps] { return ++*steps >= 400; };
  ASSERT_EQ(execute_run(plan_, shear_, checkpoints, stop_at_400).outcome, RunOutcome::interrupted);
  const std::string checkpoint = run_checkpoint_path(checkpoints, plan_.runs[shear_].id);
  truncate_to_half(checkpoint);
  const ExecutedRun resumed = execute_run(plan_, shear_, checkpoints, {});
  expect_same_as_straight(resumed);
  EXPECT_EQ(resumed.restarts, 0) << "started again, not resumed";
  EXPECT_TRUE(fs::exists(checkpoint + ".damaged"));
}

TEST_F(DamagedCheckpointTest, SpaceCheckBoundsTheCheckpointFiles) {
  // The largest checkpoint of the shear run: one step before its end, every record in it.
  const std::string checkpoints = directory("sizes");
  ASSERT_EQ(execute_run(plan_, 0, checkpoints, {}).outcome, RunOutcome::completed);
  RunHooks near_end;
  auto steps = std::make_shared<long>(0);
  near_end.stop_requested = [steps] { return ++*steps >= 899; };
  ASSERT_EQ(execute_run(plan_, shear_, checkpoints, near_end).outcome, RunOutcome::interrupted);
  for (const auto& [run, path] :
       {std::pair{std::size_t{0}, relaxed_state_path(checkpoints, plan_.runs[0].id)},
        std::pair{shear_, run_checkpoint_path(checkpoints, plan_.runs[shear_].id)}}) {
    const double actual = static_cast<double>(fs::file_size(path));
    const double expected = static_cast<double>(expected_checkpoint_bytes(plan_.runs[run]));
    EXPECT_GE(expected, actual) << path;
    EXPECT_LE(expected, 2.5 * actual) << path;
  }
}

}  // namespace
}  // namespace orowan::engine
