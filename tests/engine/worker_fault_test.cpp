// What a run's exception becomes in the master's hands (engine/farm/worker_fault.hpp): a refusal
// of the storage or the machine is a resource fault (the run is retried on resume and the
// campaign stops), anything else a data fault (the run fails with the cause as its reason).

#include "engine/farm/worker_fault.hpp"

#include <gtest/gtest.h>

#include <cerrno>
#include <filesystem>
#include <new>
#include <stdexcept>

#include "engine/store/storage_fault.hpp"
#include "hdf5/error.hpp"

namespace orowan::engine {
namespace {

template <class Exception>
WorkerFault fault_of(const Exception& exception) {
  try {
    throw exception;
  } catch (...) {
    return current_fault(7);
  }
}

TEST(WorkerFault, StorageRefusalsAreResourceFaults) {
  const WorkerFault full = fault_of(StorageFault("cannot write the checkpoint 'c.h5': full"));
  EXPECT_EQ(full.kind, FaultKind::resource);
  EXPECT_EQ(full.run, 7u);
  EXPECT_EQ(full.cause, "cannot write the checkpoint 'c.h5': full");
  EXPECT_EQ(
      fault_of(hdf5::Error("HDF5: cannot close file 'x': No space left on device", ENOSPC)).kind,
      FaultKind::resource);
  EXPECT_EQ(fault_of(std::filesystem::filesystem_error(
                         "rename", std::make_error_code(std::errc::read_only_file_system)))
                .kind,
            FaultKind::resource);
  EXPECT_EQ(fault_of(std::bad_alloc()).kind, FaultKind::resource);
}

TEST(WorkerFault, OtherErrorsAreTheRunsOwn) {
  const WorkerFault bad = fault_of(std::invalid_argument("checkpoint lacks 'x'"));
  EXPECT_EQ(bad.kind, FaultKind::data);
  EXPECT_EQ(bad.cause, "checkpoint lacks 'x'");
  EXPECT_EQ(fault_of(hdf5::Error("HDF5: cannot open dataset 'reals/x'")).kind, FaultKind::data);
}

TEST(StorageFault, OneLineWithNeedAndFreeSpace) {
  const StorageFault fault = storage_fault("the checkpoint 'c.h5' of run r", "/tmp/c.h5", 212'000,
                                           "No space left on device");
  const std::string line = fault.what();
  EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_EQ(line.rfind("cannot write the checkpoint 'c.h5' of run r: No space left on device; it "
                       "needs 212 kB, ",
                       0),
            0u)
      << line;
  EXPECT_NE(line.find(" are free on its file system"), std::string::npos) << line;
}

}  // namespace
}  // namespace orowan::engine
