// The recorded series of a checkpoint (engine/checkpoint/checkpoint_file.hpp): written and read
// back column by column, by the store's names; a column the file lacks (a checkpoint from
// before that observable was recorded) reads as NaN of the run's length instead of failing.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "engine/checkpoint/checkpoint_file.hpp"
#include "engine/checkpoint/file_seal.hpp"
#include "hdf5/error.hpp"
#include "hdf5/file.hpp"
#include "hdf5/link.hpp"
#include "hdf5/property_list.hpp"

namespace orowan::engine {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t seal_size = 32;  // file_seal.hpp
constexpr const char* run_id = "00000000feedbeef";

// A checkpoint of a shear run with `records` records, column k holding 100 k + record.
RunCheckpoint checkpoint_with_series(std::size_t records) {
  RunCheckpoint checkpoint;
  checkpoint.run_id = run_id;
  for (std::size_t k = 0; k < observable_count; ++k)
    for (std::size_t r = 0; r < records; ++r)
      checkpoint.series.columns[k].push_back(100.0 * static_cast<double>(k) +
                                             static_cast<double>(r));
  return checkpoint;
}

// Removes series/<name> from a sealed checkpoint and seals it again, as a checkpoint written
// before that column existed would read.
void remove_series_column(const std::string& path, const std::string& name) {
  fs::resize_file(path, fs::file_size(path) - seal_size);
  {
    const hdf5::File file =
        hdf5::File::open(path, hdf5::File::Mode::read_write, hdf5::serial_file_access(false));
    hdf5::remove_if_exists(file, "series/" + name);
  }
  seal_file(path);
}

class CheckpointSeriesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    hdf5::disable_automatic_error_printing();
    path_ = (fs::temp_directory_path() /
             ("orowan_checkpoint_series_" + std::to_string(::getpid()) + ".h5"))
                .string();
  }
  void TearDown() override { fs::remove(path_); }
  std::string path_;
};

TEST_F(CheckpointSeriesTest, EveryColumnReadsBackByName) {
  const RunCheckpoint written = checkpoint_with_series(5);
  write_checkpoint_file(path_, written);
  const auto read = read_checkpoint_file(path_, run_id);
  ASSERT_TRUE(read.has_value());
  for (std::size_t k = 0; k < observable_count; ++k)
    EXPECT_EQ(read->series.columns[k], written.series.columns[k]) << store_layout::observables[k];
}

TEST_F(CheckpointSeriesTest, MissingColumnReadsAsNotMeasured) {
  const RunCheckpoint written = checkpoint_with_series(7);
  write_checkpoint_file(path_, written);
  remove_series_column(path_, "core_y");
  const auto read = read_checkpoint_file(path_, run_id);
  ASSERT_TRUE(read.has_value());
  const std::vector<double>& core_y = read->series.core_y();
  ASSERT_EQ(core_y.size(), 7u);
  for (const double value : core_y) EXPECT_TRUE(std::isnan(value));
  EXPECT_EQ(read->series.size(), 7u);
  EXPECT_EQ(read->series.sigma_xy(), written.series.sigma_xy());
  EXPECT_EQ(read->series.core_x(), written.series.core_x());
}

}  // namespace
}  // namespace orowan::engine
