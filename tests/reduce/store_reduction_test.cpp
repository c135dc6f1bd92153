// The reducer on a synthetic store (tests/reduce/synthetic_store.hpp) whose shear runs hold
// known series: constants plus AR(1) noise of known variance after a transient. Checks the
// steady means and block-averaged errors against the exact AR(1) standard error
// (tests/reduce/ar1.hpp), the short-series flag, failed runs left out, and the reduced table
// written back into the store and to CSV.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "hdf5/dataset.hpp"
#include "hdf5/file.hpp"
#include "hdf5/object.hpp"
#include "hdf5/property_list.hpp"
#include "reduce/reduced_columns.hpp"
#include "reduce/reduction.hpp"
#include "tests/reduce/synthetic_store.hpp"
#include "tests/stats/ar1.hpp"

namespace orowan::reduce {
namespace {

using testing::ar1_mean_standard_error;
using testing::ar1_series;
using testing::observable_index;

// 3 rates x 2 mu_p = 6 shear runs of 40960 records (shear_steps / record_interval), from one
// relaxation.
constexpr const char* campaign_yaml = R"(name: synthetic
store: synthetic.h5
material: {density: 1000, diameter: 1.0e-3, youngs_modulus: 1.0e6, poisson_ratio: 0.45}
time_step: 8.9e-6
protocol: {relaxation_steps: 10, shear_steps: 40960, record_interval: 1, checkpoint_interval: 1000}
grid:
  sizes: [[20, 8]]
  alpha: [0.05]
  shear_rate: [0.1, 0.3, 1.0]
  friction: [0, 0.1]
  restitution: [0.4]
)";

constexpr std::size_t records = 40960, window = 8192;  // final 20%
constexpr std::size_t short_run = 4, failed_run = 5, short_records = 40;
constexpr double phi_stress = 0.9, phi_deficit = 0.7;

// The truth of shear run k.
double pressure(std::size_t k) {
  return 1000.0 * (1.0 + static_cast<double>(k));
}
double friction_truth(std::size_t k) {
  return 0.01 * (1.0 + static_cast<double>(k));
}
double deficit_truth(std::size_t k) {
  return 5.0 + static_cast<double>(k);
}
double pressure_sd(std::size_t k) {
  return 0.05 * pressure(k);
}
double shear_noise_sd(std::size_t k) {
  return 0.002 * pressure(k);
}
constexpr double deficit_sd = 1.0;

// sigma_yy = P + a, sigma_xy = -mu sigma_yy + b, deficit = D + c after a transient over the
// first half (sigma_yy at 3P, sigma_xy and the deficit at 0), a, b, c independent AR(1).
engine::RecordedSeries known_series(const engine::PlannedRun& run, std::size_t k) {
  const std::size_t n = k == short_run ? short_records : records;
  std::mt19937_64 random(100 + k);
  engine::RecordedSeries series = testing::zero_series(run, n);
  const std::vector<double> a = ar1_series(n, phi_stress, pressure_sd(k), random);
  const std::vector<double> b = ar1_series(n, phi_stress, shear_noise_sd(k), random);
  const std::vector<double> c = ar1_series(n, phi_deficit, deficit_sd, random);
  auto& sigma_xx = series.columns[observable_index("sigma_xx")];
  auto& sigma_yy = series.columns[observable_index("sigma_yy")];
  auto& sigma_xy = series.columns[observable_index("sigma_xy")];
  auto& deficit = series.columns[observable_index("coordination_deficit")];
  for (std::size_t t = 0; t < n; ++t) {
    const bool transient = t < n / 2;
    sigma_yy[t] = (transient ? 3.0 * pressure(k) : pressure(k)) + a[t];
    sigma_xx[t] = sigma_yy[t];
    sigma_xy[t] = transient ? b[t] : -friction_truth(k) * sigma_yy[t] + b[t];
    deficit[t] = (transient ? 0.0 : deficit_truth(k)) + c[t];
  }
  return series;
}

class StoreReduction : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    path_ = (std::filesystem::temp_directory_path() /
             ("orowan_reduce_test_" + std::to_string(::getpid()) + ".h5"))
                .string();
    testing::SyntheticStore spec{
        .yaml = campaign_yaml, .series = known_series, .failed_shear_runs = {failed_run}};
    testing::write_synthetic_store(path_, spec);
    reduction_ = new Reduction(reduce_store(path_, {}));
  }
  static void TearDownTestSuite() {
    delete reduction_;
    std::filesystem::remove(path_);
  }
  static const ReducedRun& run(std::size_t k) {
    for (const ReducedRun& r : reduction_->runs)
      if (r.run_row == static_cast<std::int64_t>(k + reduction_->counts.relaxations)) return r;
    throw std::runtime_error("run not reduced");
  }
  static std::string path_;
  static Reduction* reduction_;
};
std::string StoreReduction::path_;
Reduction* StoreReduction::reduction_ = nullptr;

TEST_F(StoreReduction, FailedRunsAreCountedAndLeftOut) {
  EXPECT_EQ(reduction_->counts.relaxations, 1u);
  EXPECT_EQ(reduction_->counts.shear_done, 5u);
  EXPECT_EQ(reduction_->counts.shear_failed, 1u);
  EXPECT_EQ(reduction_->runs.size(), 5u);
}

// Reference: the constants of known_series. Tolerances: the steady mean within 4 exact
// standard errors of the AR(1) mean over the window (n = 8192); the block-averaged error
// within 45% of the exact one (the blocking level with 32 blocks is uncertain by
// 1/sqrt(62) = 13%: 3 of those, plus a finite-block bias below 5%); mu_b's error by the delta
// method is SE(b)/P (the sigma_yy noise cancels in the ratio), whereas independent propagation
// would give sqrt(SE_b^2 + mu^2 SE_a^2)/P, up to 2.6 times larger here.
TEST_F(StoreReduction, SteadyMeansAndErrorsMatchTheKnownSeries) {
  for (std::size_t k = 0; k < 4; ++k) {
    SCOPED_TRACE("shear run " + std::to_string(k));
    const ReducedRun& r = run(k);
    EXPECT_EQ(r.records, static_cast<std::int64_t>(records));
    EXPECT_EQ(r.window_records, static_cast<std::int64_t>(window));
    const double se_yy = ar1_mean_standard_error(window, phi_stress, pressure_sd(k));
    const double se_mu =
        ar1_mean_standard_error(window, phi_stress, shear_noise_sd(k)) / pressure(k);
    const double se_deficit = ar1_mean_standard_error(window, phi_deficit, deficit_sd);
    EXPECT_NEAR(r.sigma_yy.mean, pressure(k), 4.0 * se_yy);
    EXPECT_NEAR(r.sigma_yy.error / se_yy, 1.0, 0.45);
    EXPECT_NEAR(r.mu_b.mean, friction_truth(k), 4.0 * se_mu);
    EXPECT_NEAR(r.mu_b.error / se_mu, 1.0, 0.45);
    EXPECT_NEAR(r.coordination_deficit.mean, deficit_truth(k), 4.0 * se_deficit);
    EXPECT_NEAR(r.coordination_deficit.error / se_deficit, 1.0, 0.45);
    EXPECT_TRUE(r.mu_b.reliable);
    EXPECT_TRUE(r.errors_reliable);
    EXPECT_GE(r.mu_b.block_size, 64u);  // tau_int = 9.5 records: the plateau, not the rise
    // I = shear_rate d / sqrt(P/rho) with its propagated error I dP/(2P).
    const double inertial = r.shear_rate * 1e-3 / std::sqrt(pressure(k) / 1000.0);
    EXPECT_NEAR(r.inertial_number, inertial, 4.0 * inertial * se_yy / (2.0 * pressure(k)));
    EXPECT_NEAR(r.inertial_number_error,
                r.inertial_number * r.sigma_yy.error / (2 * r.sigma_yy.mean), 1e-15);
  }
}

TEST_F(StoreReduction, ShortSeriesIsFlagged) {
  const ReducedRun& r = run(short_run);
  EXPECT_EQ(r.records, static_cast<std::int64_t>(short_records));
  EXPECT_EQ(r.window_records, 8);
  EXPECT_FALSE(r.errors_reliable);
  EXPECT_FALSE(r.mu_b.reliable);
}

// v_d/v_s and kappa come from the run table; the run table's v_d over v_s is the ratio.
TEST_F(StoreReduction, RateVariablesComeFromTheRunTable) {
  const hdf5::File file =
      hdf5::File::open(path_, hdf5::File::Mode::read_only, hdf5::serial_file_access(false));
  const hdf5::Group runs = hdf5::Group::open(file, "/results/runs");
  const auto v_d = hdf5::read_vector<double>(runs, "v_d");
  const auto v_s = hdf5::read_vector<double>(runs, "v_s");
  for (const ReducedRun& r : reduction_->runs) {
    const auto row = static_cast<std::size_t>(r.run_row);
    EXPECT_DOUBLE_EQ(r.velocity_ratio, v_d[row] / v_s[row]);
  }
}

// The table written back: one column per quantity, one row per reduced run, the values the
// reduction holds; the settings as attributes; written twice, the second replaces the first.
TEST_F(StoreReduction, ReducedTableIsWrittenBackIntoTheStore) {
  write_reduction(path_, *reduction_);
  write_reduction(path_, *reduction_);
  const hdf5::File file =
      hdf5::File::open(path_, hdf5::File::Mode::read_only, hdf5::serial_file_access(false));
  const hdf5::Group reduced = hdf5::Group::open(file, "/results/reduced");
  const auto mu_b = hdf5::read_vector<double>(reduced, "mu_b");
  const auto single = hdf5::read_vector<std::int8_t>(reduced, "single_dislocation");
  const auto ids = hdf5::Dataset::open(reduced, "id").read_strings();
  ASSERT_EQ(mu_b.size(), reduction_->runs.size());
  ASSERT_EQ(ids.size(), reduction_->runs.size());
  for (std::size_t i = 0; i < mu_b.size(); ++i) {
    EXPECT_EQ(mu_b[i], reduction_->runs[i].mu_b.mean);
    EXPECT_EQ(single[i] != 0, reduction_->runs[i].single_dislocation);
    EXPECT_EQ(ids[i], reduction_->runs[i].id);
  }
  EXPECT_EQ(hdf5::read_real_attribute(reduced, "window_fraction"), 0.2);
  EXPECT_EQ(hdf5::read_real_attribute(reduced, "regime_threshold"), 0.5);
  // The store's labels (store_schema.hpp) and the table's first ones (unit, meaning).
  const hdf5::Dataset sigma_yy = hdf5::Dataset::open(reduced, "sigma_yy");
  EXPECT_EQ(hdf5::read_string_attribute(sigma_yy, "units"), "Pa");
  EXPECT_EQ(hdf5::read_string_attribute(sigma_yy, "unit"), "Pa");
  EXPECT_EQ(hdf5::read_string_attribute(sigma_yy, "description"),
            hdf5::read_string_attribute(sigma_yy, "meaning"));
  const hdf5::Dataset records = hdf5::Dataset::open(reduced, "records");
  EXPECT_EQ(hdf5::read_string_attribute(records, "units"), "1");
  EXPECT_EQ(hdf5::read_string_attribute(records, "unit"), "");
  EXPECT_FALSE(hdf5::read_string_attribute(records, "long_name").empty());
}

// Every column's store type is the type of its cells (flags as int8).
TEST(ReducedColumns, TypesMatchTheCells) {
  const ReducedRun run;
  for (const ReducedColumn& column : reduced_columns()) {
    const ReducedCell cell = column.cell(run);
    switch (column.description.type) {
      case store_schema::Type::string:
        EXPECT_TRUE(std::holds_alternative<std::string>(cell)) << column.name();
        break;
      case store_schema::Type::int8:
        EXPECT_TRUE(std::holds_alternative<bool>(cell)) << column.name();
        break;
      case store_schema::Type::int64:
        EXPECT_TRUE(std::holds_alternative<std::int64_t>(cell)) << column.name();
        break;
      case store_schema::Type::float64:
        EXPECT_TRUE(std::holds_alternative<double>(cell)) << column.name();
        break;
    }
  }
}

// CSV: a header of the column names, one line per run; numbers round-trip exactly.
TEST_F(StoreReduction, CsvHoldsTheSameTable) {
  const std::string csv = path_ + ".csv";
  write_csv(csv, reduction_->runs);
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  std::vector<std::string> names;
  std::stringstream header_stream(header);
  for (std::string name; std::getline(header_stream, name, ',');) names.push_back(name);
  const auto mu_column = std::find(names.begin(), names.end(), "mu_b") - names.begin();
  ASSERT_LT(static_cast<std::size_t>(mu_column), names.size());
  std::size_t lines = 0;
  for (std::string line; std::getline(in, line); ++lines) {
    std::vector<std::string> fields;
    std::stringstream stream(line);
    for (std::string field; std::getline(stream, field, ',');) fields.push_back(field);
    ASSERT_EQ(fields.size(), names.size());
    EXPECT_EQ(std::stod(fields[static_cast<std::size_t>(mu_column)]),
              reduction_->runs[lines].mu_b.mean);
  }
  EXPECT_EQ(lines, reduction_->runs.size());
  std::filesystem::remove(csv);
}

TEST(StoreReader, RefusesAFileThatIsNotAStore) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("orowan_not_a_store_" + std::to_string(::getpid()) + ".h5"))
                               .string();
  { hdf5::File::create(path, hdf5::serial_file_access()); }
  try {
    reduce_store(path, {});
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("/campaign/yaml is missing"), std::string::npos)
        << error.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace orowan::reduce
