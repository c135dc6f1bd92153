// The store (engine/store/): created from a plan with every dataset up front, parameters and
// derived quantities in the run table, row writes that read back exactly, and the copy that
// extends a store by run id; snapshots only in stores of campaigns that ask for them.

#include "engine/store/store.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "engine/campaign/campaign.hpp"
#include "engine/campaign/run_plan.hpp"
#include "engine/store/store_extension.hpp"
#include "engine/store/store_size.hpp"
#include "hdf5/dataset.hpp"
#include "hdf5/dimension_scale.hpp"
#include "store/store_schema.hpp"
#include "tiny_campaign_text.hpp"

namespace orowan::engine {
namespace {

class StoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::temp_directory_path() /
                 ("orowan_store_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }
  std::string path(const char* name) const { return (directory_ / name).string(); }
  std::filesystem::path directory_;
};

RecordedSeries some_series(std::size_t length, double offset) {
  RecordedSeries series;
  for (std::size_t i = 0; i < length; ++i) {
    kernel::Observables o;
    o.step = static_cast<long>(50 * (i + 1));
    o.strain = offset + 0.001 * static_cast<double>(i);
    o.sigma_yy = 1.0 / 3.0 + offset;
    engine::append(series, o);
  }
  return series;
}

ParticleState some_state(std::size_t particles, double offset) {
  ParticleState state;
  for (std::size_t i = 0; i < particles; ++i) {
    state.x.push_back(offset + 1e-3 * static_cast<double>(i));
    state.y.push_back(std::sqrt(2.0) * static_cast<double>(i));
    state.vx.push_back(-1.0);
    state.vy.push_back(0.5);
    state.omega.push_back(0.0);
    state.contacts.push_back(static_cast<std::int64_t>(i % 7));
  }
  return state;
}

// Every entry of store/store_schema.hpp is a dataset of a new store, of the entry's type,
// labelled with its units, long_name and description, and with the dimension scales of its group
// attached; shear_row and the scales hold the row indices docs/store.md gives.
template <std::size_t N>
void expect_schema_datasets(const hdf5::File& file, const std::string& group,
                            const std::array<store_schema::Dataset, N>& table, unsigned rank) {
  for (const store_schema::Dataset& entry : table) {
    const std::string path = group + "/" + std::string(entry.name);
    ASSERT_TRUE(hdf5::exists(file, path)) << path;
    const hdf5::Dataset dataset = hdf5::Dataset::open(file, path);
    EXPECT_EQ(dataset.dimensions().size(), rank) << path;
    EXPECT_EQ(hdf5::read_string_attribute(dataset, "units"), entry.units) << path;
    EXPECT_EQ(hdf5::read_string_attribute(dataset, "long_name"), entry.long_name) << path;
    EXPECT_EQ(hdf5::read_string_attribute(dataset, "description"), entry.description) << path;
    const hdf5::Handle type = dataset.file_type();
    const H5T_class_t type_class = H5Tget_class(type.id());
    switch (entry.type) {
      case store_schema::Type::int8:
      case store_schema::Type::int64:
        EXPECT_EQ(type_class, H5T_INTEGER) << path;
        EXPECT_EQ(H5Tget_size(type.id()), entry.type == store_schema::Type::int8 ? 1u : 8u);
        break;
      case store_schema::Type::float64:
        EXPECT_EQ(type_class, H5T_FLOAT) << path;
        EXPECT_EQ(H5Tget_size(type.id()), 8u) << path;
        break;
      case store_schema::Type::string:
        EXPECT_EQ(hdf5::fixed_string_length(type.id()), entry.width) << path;
        break;
    }
    for (unsigned dimension = 0; dimension < rank; ++dimension) {
      EXPECT_TRUE(hdf5::has_dimension_scale(dataset, dimension)) << path << " " << dimension;
    }
  }
}

TEST_F(StoreTest, EveryDatasetIsLabelledAndScaledFromTheSchema) {
  const Campaign campaign = parse_campaign(testing::tiny_campaign_yaml(), "tiny.yaml");
  const RunPlan plan = plan_runs(campaign);
  const std::string file = path("schema.h5");
  {
    Store store = Store::create(MPI_COMM_WORLD, file, campaign, plan);
    store.close();
  }
  const Store store = Store::open_serial(file);
  const hdf5::File& h5 = store.file();
  namespace layout = store_layout;
  expect_schema_datasets(h5, layout::runs, store_schema::run_parameters, 1);
  expect_schema_datasets(h5, layout::runs, store_schema::run_state, 1);
  expect_schema_datasets(h5, layout::provenance_runs, store_schema::provenance_runs, 1);
  expect_schema_datasets(h5, layout::provenance_runs, store_schema::provenance_phase_seconds, 1);
  expect_schema_datasets(h5, layout::series, store_schema::series, 2);
  expect_schema_datasets(h5, layout::relaxed, store_schema::particle_fields, 2);
  expect_schema_datasets(h5, layout::final_state, store_schema::particle_fields, 2);
  EXPECT_EQ(hdf5::read_string_attribute(hdf5::Dataset::open(h5, layout::campaign_yaml), "units"),
            "1");

  const std::vector<std::int64_t> rows = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  const std::vector<std::int64_t> shear_rows = {-1, -1, 0, 1, 2, 3, 4, 5, 6, 7};
  const std::vector<std::int64_t> shear_run_rows = {2, 3, 4, 5, 6, 7, 8, 9};
  EXPECT_EQ(hdf5::read_vector<std::int64_t>(h5, "/results/runs/run"), rows);
  EXPECT_EQ(hdf5::read_vector<std::int64_t>(h5, "/provenance/runs/run"), rows);
  EXPECT_EQ(hdf5::read_vector<std::int64_t>(h5, "/results/runs/shear_row"), shear_rows);
  EXPECT_EQ(hdf5::read_vector<std::int64_t>(h5, "/results/series/run"), shear_run_rows);
  EXPECT_EQ(hdf5::read_vector<std::int64_t>(h5, "/results/final/run"), shear_run_rows);
  EXPECT_EQ(hdf5::read_vector<std::int64_t>(h5, "/results/relaxed/run"),
            (std::vector<std::int64_t>{0, 1}));
  EXPECT_EQ(hdf5::read_vector<std::int64_t>(h5, "/results/series/record").size(), 900u / 50u);
  const auto particles = hdf5::read_vector<std::int64_t>(h5, "/results/final/particle");
  ASSERT_EQ(particles.size(), 51u);
  EXPECT_EQ(particles.back(), 50);
  EXPECT_FALSE(hdf5::exists(h5, layout::snapshots)) << "a campaign without snapshots has none";
  EXPECT_FALSE(store.has_snapshots());
}

const std::string snapshot_protocol = ", snapshot_interval: 150";

// A store of a campaign with snapshots holds /results/snapshots: the schema's snapshot_times
// [run, snapshot] and its particle_fields [run, snapshot, particle], scaled and labelled.
TEST_F(StoreTest, SnapshotsAreLabelledAndScaledFromTheSchema) {
  const Campaign campaign =
      parse_campaign(testing::tiny_campaign_yaml("[1, 3]", snapshot_protocol), "tiny.yaml");
  const RunPlan plan = plan_runs(campaign);
  const std::string file = path("snapshot_schema.h5");
  {
    Store store = Store::create(MPI_COMM_WORLD, file, campaign, plan);
    store.close();
  }
  const Store store = Store::open_serial(file);
  const hdf5::File& h5 = store.file();
  namespace layout = store_layout;
  ASSERT_TRUE(store.has_snapshots());
  EXPECT_EQ(store.shape().snapshots, 900u / 150u);
  expect_schema_datasets(h5, layout::snapshots, store_schema::snapshot_times, 2);
  expect_schema_datasets(h5, layout::snapshots, store_schema::particle_fields, 3);
  EXPECT_EQ(hdf5::read_vector<std::int64_t>(h5, "/results/snapshots/run"),
            (std::vector<std::int64_t>{2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(hdf5::read_vector<std::int64_t>(h5, "/results/snapshots/snapshot"),
            (std::vector<std::int64_t>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(hdf5::read_vector<std::int64_t>(h5, "/results/snapshots/particle").size(), 51u);
  EXPECT_EQ(hdf5::Dataset::open(h5, "/results/snapshots/x").dimensions(),
            (hdf5::Dimensions{8, 6, 51}));
  EXPECT_EQ(store.snapshots().count(0), 0u) << "no run has ended";
  EXPECT_EQ(hdf5::read_integer_attribute(hdf5::Group::open(h5, layout::campaign),
                                         layout::campaign_attribute::snapshot_interval),
            150);
}

SnapshotSeries some_snapshots(std::size_t count, std::size_t particles) {
  SnapshotSeries snapshots;
  for (std::size_t k = 0; k < count; ++k) {
    const auto step = static_cast<std::int64_t>(150 * (k + 1));
    snapshots.append(step, 1e-3 * static_cast<double>(step), 8.9e-6 * static_cast<double>(step),
                     some_state(particles, static_cast<double>(k)));
  }
  return snapshots;
}

// Snapshot rows read back exactly, unwritten slots stay at their fill values, and an extended
// store (one more shear rate) holds the snapshots of the runs it copied.
TEST_F(StoreTest, SnapshotsReadBackAndSurviveExtension) {
  const Campaign campaign =
      parse_campaign(testing::tiny_campaign_yaml("[1, 3]", snapshot_protocol), "tiny.yaml");
  const RunPlan plan = plan_runs(campaign);
  const std::string old_file = path("old_snapshots.h5");
  const SnapshotSeries written = some_snapshots(4, 51);  // a run that stopped at step 600
  {
    Store store = Store::create(MPI_COMM_WORLD, old_file, campaign, plan);
    store.runs().write_record(3, RunRecord{.status = RunStatus::done,
                                           .steps_done = 600,
                                           .failure_step = -1,
                                           .failure_reason = "",
                                           .stop_reason = "converged",
                                           .series_length = 12});
    store.snapshots().write(1, written);
    store.close();
  }
  const auto expect_written = [&](const Store& store, std::size_t shear_row) {
    EXPECT_EQ(store.snapshots().count(shear_row), 4u);
    const SnapshotSeries read = store.snapshots().read(shear_row, 51);
    ASSERT_EQ(read.size(), 4u);
    EXPECT_EQ(read.step, written.step);
    EXPECT_EQ(read.strain, written.strain);
    EXPECT_EQ(read.time, written.time);
    for (std::size_t k = 0; k < 4; ++k) {
      EXPECT_EQ(read.states[k].x, written.states[k].x);
      EXPECT_EQ(read.states[k].omega, written.states[k].omega);
      EXPECT_EQ(read.states[k].contacts, written.states[k].contacts);
    }
  };
  {
    const Store store = Store::open_serial(old_file);
    expect_written(store, 1);
    const auto steps = hdf5::read_vector<std::int64_t>(store.file(), "/results/snapshots/step");
    EXPECT_EQ(steps[6 + 4], -1) << "slot 4 of shear row 1 was never written";
    EXPECT_EQ(store.snapshots().count(0), 0u);
  }
  const Campaign extended = parse_campaign(
      testing::tiny_campaign_yaml("[1, 2, 3]", snapshot_protocol), "tiny_extended.yaml");
  const RunPlan extended_plan = plan_runs(extended);
  const std::string new_file = path("new_snapshots.h5");
  {
    Store fresh = Store::create(MPI_COMM_WORLD, new_file, extended, extended_plan);
    const Store old = Store::open_serial(old_file);
    copy_runs(old, fresh, extended_plan);
    fresh.close();
  }
  const Store store = Store::open_serial(new_file);
  const auto ids = store.runs().ids();
  const auto row =
      static_cast<std::size_t>(std::find(ids.begin(), ids.end(), plan.runs[3].id) - ids.begin());
  expect_written(store, row - extended_plan.relaxation_count);
}

TEST_F(StoreTest, CreatesEveryDatasetWithParametersAndDerivedQuantities) {
  const Campaign campaign = parse_campaign(testing::tiny_campaign_yaml(), "tiny.yaml");
  const RunPlan plan = plan_runs(campaign);
  const std::string file = path("created.h5");
  {
    Store store = Store::create(MPI_COMM_WORLD, file, campaign, plan);
    store.close();
  }
  const Store store = Store::open_serial(file);
  EXPECT_EQ(store.campaign_name(), "engine_unit");
  EXPECT_EQ(store.campaign_yaml(), campaign.source_text);
  EXPECT_EQ(store.shape().relaxations, 2u);
  EXPECT_EQ(store.shape().shear_runs, 8u);
  EXPECT_EQ(store.shape().records, 900u / 50u);
  // (8, 4) crystal: N = N_x N_y + N_y/2 = 34 mobile, walls N_x + N_x + 1 = 17 (bicrystal.hpp).
  EXPECT_EQ(store.shape().max_particles, 51u);
  EXPECT_NE(store.mpi_io_layer(), "");

  const hdf5::File& h5 = store.file();
  const auto ids = store.runs().ids();
  for (std::size_t r = 0; r < plan.runs.size(); ++r) EXPECT_EQ(ids[r], plan.runs[r].id);
  const auto N = hdf5::read_vector<std::int64_t>(h5, "/results/runs/N");
  const auto L = hdf5::read_vector<double>(h5, "/results/runs/L");
  const auto b = hdf5::read_vector<double>(h5, "/results/runs/b");
  const auto v_d = hdf5::read_vector<double>(h5, "/results/runs/v_d");
  const auto H = hdf5::read_vector<double>(h5, "/results/runs/H");
  const auto rate = hdf5::read_vector<double>(h5, "/results/runs/shear_rate");
  const auto kind = hdf5::read_vector<std::int8_t>(h5, "/results/runs/kind");
  for (std::size_t r = 0; r < plan.runs.size(); ++r) {
    EXPECT_EQ(N[r], 34);
    EXPECT_DOUBLE_EQ(b[r], (1.0 - 0.05) * 1e-3) << "b = (1 - alpha) d";
    EXPECT_DOUBLE_EQ(L[r], 8 * b[r]) << "L = N_x b";
    EXPECT_DOUBLE_EQ(H[r], std::sqrt(3.0) * 5 * b[r] / 2) << "H = sqrt(3) (N_y + 1) b / 2";
    EXPECT_DOUBLE_EQ(v_d[r], L[r] * H[r] * rate[r] / b[r]) << "v_d = L H rate / b";
    EXPECT_EQ(kind[r], r < 2 ? 0 : 1);
  }
  for (const RunRecord& record : store.runs().records()) {
    EXPECT_EQ(record.status, RunStatus::pending);
    EXPECT_EQ(record.failure_step, -1);
  }
  const auto strain = hdf5::Dataset::open(h5, "/results/series/strain").read<double>();
  EXPECT_EQ(strain.size(), 8u * 18u);
  for (const double value : strain) EXPECT_TRUE(std::isnan(value)) << "unwritten is NaN";
}

TEST_F(StoreTest, RowsWrittenByRunReadBackAndSurviveExtension) {
  const Campaign campaign = parse_campaign(testing::tiny_campaign_yaml(), "tiny.yaml");
  const RunPlan plan = plan_runs(campaign);
  const std::string old_file = path("old.h5");
  {
    Store store = Store::create(MPI_COMM_WORLD, old_file, campaign, plan);
    RunRecord done;
    done.status = RunStatus::done;
    done.steps_done = 700;
    done.stop_reason = "completed";
    store.runs().write_record(0, done);
    store.relaxed().write(0, some_state(51, 0.25));
    store.runs().write_record(
        3, RunRecord{.status = RunStatus::failed,
                     .steps_done = 450,
                     .failure_step = 450,
                     .failure_reason = "overlap 0.31 d exceeds the physical bound 0.25 d",
                     .stop_reason = "failed",
                     .series_length = 9});
    store.series().write(1, some_series(9, 0.5));
    store.final_states().write(1, some_state(51, 0.75));
    ProvenanceRecord provenance;
    provenance.host = "node7";
    provenance.rank = 2;
    provenance.wall_seconds = 1.5;
    store.runs().write_provenance(3, provenance);
    store.close();
  }
  const Campaign extended =
      parse_campaign(testing::tiny_campaign_yaml("[1, 2, 3]"), "tiny_extended.yaml");
  const RunPlan extended_plan = plan_runs(extended);
  ASSERT_EQ(extended_plan.runs.size(), 14u);
  const std::string new_file = path("new.h5");
  {
    Store fresh = Store::create(MPI_COMM_WORLD, new_file, extended, extended_plan);
    const Store old = Store::open_serial(old_file);
    EXPECT_EQ(copy_runs(old, fresh, extended_plan), 10u) << "every old run is in the new plan";
    fresh.close();
  }
  const Store store = Store::open_serial(new_file);
  const auto ids = store.runs().ids();
  const auto records = store.runs().records();
  const auto row_of = [&](const std::string& id) {
    return static_cast<std::size_t>(std::find(ids.begin(), ids.end(), id) - ids.begin());
  };
  const std::size_t relaxation = row_of(plan.runs[0].id);
  EXPECT_EQ(records[relaxation].status, RunStatus::done);
  const ParticleState relaxed = store.relaxed().read(relaxation, 51);
  EXPECT_EQ(relaxed.x, some_state(51, 0.25).x);
  EXPECT_EQ(relaxed.contacts, some_state(51, 0.25).contacts);

  const std::size_t failed = row_of(plan.runs[3].id);
  EXPECT_EQ(records[failed].status, RunStatus::failed);
  EXPECT_EQ(records[failed].failure_step, 450);
  EXPECT_EQ(records[failed].failure_reason, "overlap 0.31 d exceeds the physical bound 0.25 d");
  const std::size_t shear_row = failed - extended_plan.relaxation_count;
  const RecordedSeries series = store.series().read(shear_row, 18);
  const RecordedSeries expected = some_series(9, 0.5);
  for (std::size_t k = 0; k < observable_count; ++k) {
    for (std::size_t i = 0; i < 9; ++i) EXPECT_EQ(series.columns[k][i], expected.columns[k][i]);
    for (std::size_t i = 9; i < 18; ++i) EXPECT_TRUE(std::isnan(series.columns[k][i]));
  }
  EXPECT_EQ(store.final_states().read(shear_row, 51).y, some_state(51, 0.75).y);
  EXPECT_EQ(store.runs().provenance()[failed].host, "node7");

  std::size_t pending = 0;
  for (const RunRecord& record : records) pending += record.status == RunStatus::pending;
  EXPECT_EQ(pending, 12u) << "the 4 new runs and the 8 untouched old ones";
}

TEST_F(StoreTest, RefusesFilesThatAreNotStores) {
  const std::string file = path("other.h5");
  {
    hdf5::File other = hdf5::File::create(file, hdf5::serial_file_access());
    hdf5::write_attribute(other, "format", std::string("something-else"));
  }
  EXPECT_THROW(Store::open_serial(file), StoreError);
  std::ofstream(path("garbage.h5")) << "not HDF5 at all";
  EXPECT_THROW(Store::open_serial(path("garbage.h5")), StoreError);
}

// `orowan plan` quotes the store's size before it exists (engine/store/store_size.hpp): the
// file of a freshly created store is that large, plus HDF5's metadata (attributes, scales,
// B-trees: well under 1 MB for the tiny campaign).
TEST_F(StoreTest, FileIsAsLargeAsThePlanSays) {
  const Campaign campaign = parse_campaign(testing::tiny_campaign_yaml(), "tiny.yaml");
  const RunPlan plan = plan_runs(campaign);
  const std::string file = path("size.h5");
  {
    Store store = Store::create(MPI_COMM_WORLD, file, campaign, plan);
    store.close();
  }
  const auto expected = static_cast<double>(expected_store_bytes(store_shape(plan)));
  const auto actual = static_cast<double>(std::filesystem::file_size(file));
  EXPECT_GE(actual, expected);
  EXPECT_LE(actual, expected + 1e6) << "expected " << expected << " B";
}

// The same with snapshots, which are most of such a store: 8 shear runs x 6 snapshots x 51
// particles x (5 float64 + 1 int64) = 117504 B of particle fields, + 8 x 6 x 24 B of step,
// strain and time.
TEST_F(StoreTest, FileWithSnapshotsIsAsLargeAsThePlanSays) {
  const Campaign campaign =
      parse_campaign(testing::tiny_campaign_yaml("[1, 3]", snapshot_protocol), "tiny.yaml");
  const RunPlan plan = plan_runs(campaign);
  const Campaign without = parse_campaign(testing::tiny_campaign_yaml(), "tiny.yaml");
  EXPECT_EQ(expected_store_bytes(store_shape(plan)) -
                expected_store_bytes(store_shape(plan_runs(without))),
            117504u + 8u * 6u * 24u);
  const std::string file = path("size_snapshots.h5");
  {
    Store store = Store::create(MPI_COMM_WORLD, file, campaign, plan);
    store.close();
  }
  const auto expected = static_cast<double>(expected_store_bytes(store_shape(plan)));
  const auto actual = static_cast<double>(std::filesystem::file_size(file));
  EXPECT_GE(actual, expected);
  EXPECT_LE(actual, expected + 1e6) << "expected " << expected << " B";
}

}  // namespace
}  // namespace orowan::engine
