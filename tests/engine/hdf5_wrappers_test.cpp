// The RAII HDF5 wrappers (engine/hdf5/) on serial files: what is written reads back exactly,
// row writes land in their rows, fixed strings round-trip, errors name what failed.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <vector>

#include "hdf5/dataset.hpp"
#include "hdf5/error.hpp"
#include "hdf5/file.hpp"

namespace orowan::hdf5 {
namespace {

class Hdf5Wrappers : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ =
        std::filesystem::temp_directory_path() / ("orowan_hdf5_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }
  std::string path(const char* name) const { return (directory_ / name).string(); }
  std::filesystem::path directory_;
};

TEST_F(Hdf5Wrappers, ColumnsAndMatricesRoundTripRowByRow) {
  const std::string file_path = path("rows.h5");
  {
    File file = File::create(file_path, serial_file_access());
    const Dataset column = create_column<std::int64_t>(file, "table/steps", 5, -1);
    const std::vector<std::int64_t> two = {7, 8};
    column.write_rows<std::int64_t>(3, two);
    const Dataset matrix = create_matrix<double>(file, "series/strain", 3, 4,
                                                 std::numeric_limits<double>::quiet_NaN());
    const std::vector<double> row = {0.1, 0.2, 0.3, 0.4};
    matrix.write_rows<double>(1, row);
    const std::vector<double> part = {9.0, 10.0};
    matrix.write_row_part<double>(2, 1, part);
    file.close();
  }
  File file = File::open(file_path, File::Mode::read_only, serial_file_access());
  const std::vector<std::int64_t> steps = read_vector<std::int64_t>(file, "table/steps");
  EXPECT_EQ(steps, (std::vector<std::int64_t>{-1, -1, -1, 7, 8}));
  const Dataset matrix = Dataset::open(file, "series/strain");
  EXPECT_EQ(matrix.dimensions(), (Dimensions{3, 4}));
  EXPECT_EQ(matrix.row_size(), 4u);
  const std::vector<double> all = matrix.read<double>();
  for (int j = 0; j < 4; ++j) EXPECT_TRUE(std::isnan(all[j])) << "row 0 keeps its fill value";
  EXPECT_EQ(matrix.read_rows<double>(1, 1), (std::vector<double>{0.1, 0.2, 0.3, 0.4}));
  const std::vector<double> last = matrix.read_rows<double>(2, 1);
  EXPECT_TRUE(std::isnan(last[0]));
  EXPECT_EQ(last[1], 9.0);
  EXPECT_EQ(last[2], 10.0);
  EXPECT_TRUE(std::isnan(last[3]));
}

TEST_F(Hdf5Wrappers, StringsAttributesAndEmptyVectors) {
  const std::string file_path = path("strings.h5");
  {
    File file = File::create(file_path, serial_file_access());
    const Dataset names = create_string_column(file, "names", 3, 4);
    names.write_strings(1, {"ab", "toolong"});
    const std::string text = "name: tiny\nstore: tiny.h5\n";
    create_string_scalar(file, "campaign/yaml", text.size()).write_string(text);
    write_attribute(file, "format", std::string("orowan-store"));
    write_attribute(file, "format_version", std::int64_t{1});
    write_attribute(file, "format_version", std::int64_t{2});  // replaces
    write_attribute(file, "time_step", 8.9e-6);
    write_attribute(file, "empty", std::string());
    write_vector<double>(file, "nothing", std::vector<double>{});
  }
  File file = File::open(file_path, File::Mode::read_only, serial_file_access(false));
  EXPECT_EQ(Dataset::open(file, "names").read_strings(),
            (std::vector<std::string>{"", "ab", "tool"}));
  EXPECT_EQ(Dataset::open(file, "campaign/yaml").read_string(), "name: tiny\nstore: tiny.h5\n");
  EXPECT_EQ(read_string_attribute(file, "format"), "orowan-store");
  EXPECT_EQ(read_integer_attribute(file, "format_version"), 2);
  EXPECT_EQ(read_real_attribute(file, "time_step"), 8.9e-6);
  EXPECT_EQ(read_string_attribute(file, "empty"), "");
  EXPECT_TRUE(read_vector<double>(file, "nothing").empty());
  EXPECT_TRUE(exists(file, "campaign/yaml"));
  EXPECT_TRUE(exists(file, "/campaign"));
  EXPECT_FALSE(exists(file, "campaign/json"));
  EXPECT_FALSE(exists(file, "missing/deeper/path"));
}

TEST_F(Hdf5Wrappers, ErrorsNameTheFileAndTheCause) {
  const ErrorStackSilencer quiet;
  try {
    File::open(path("absent.h5"), File::Mode::read_only, serial_file_access());
    FAIL() << "opening a missing file must throw";
  } catch (const Error& error) {
    // One line: the operation, the file and the system's cause, not HDF5's whole stack.
    const std::string message = error.what();
    EXPECT_EQ(message,
              "HDF5: cannot open file '" + path("absent.h5") + "': No such file or directory");
    EXPECT_EQ(error.system_errno, ENOENT);
  }
  File file = File::create(path("bounds.h5"), serial_file_access());
  const Dataset column = create_column<double>(file, "x", 2, 0.0);
  const std::vector<double> three = {1, 2, 3};
  EXPECT_THROW(column.write_rows<double>(0, three), Error);
  EXPECT_THROW(column.write<double>(three), Error);
}

}  // namespace
}  // namespace orowan::hdf5
