#include "engine/store/build_provenance.hpp"

#include <fmt/format.h>

#include "engine/mpi/communicator.hpp"
#include "engine/store/utc_time.hpp"
#include "hdf5/object.hpp"
#include "store/store_layout.hpp"
#include "support/build_info.hpp"

namespace orowan::engine {

namespace {
constexpr const char* continued_attribute = "continued_by";
}  // namespace

std::string this_build_commit() {
  return OROWAN_GIT_COMMIT;
}

std::string store_build_commit(const hdf5::File& file) {
  const hdf5::Group provenance = hdf5::Group::open(file, store_layout::provenance);
  if (!hdf5::has_attribute(provenance, store_layout::git_commit_attribute)) return {};
  return hdf5::read_string_attribute(provenance, store_layout::git_commit_attribute);
}

std::string other_build_refusal(const std::string& store_path, const std::string& store_commit) {
  const std::string mine = this_build_commit();
  if (store_commit == mine) return {};
  const std::string theirs =
      store_commit.empty() ? "an orowan that did not record its commit" : "commit " + store_commit;
  return fmt::format(
      "{} was written by {}, this orowan is commit {}: its runs would not continue bit for bit. "
      "Continue it with the build that wrote it, or pass --allow-other-build to continue "
      "anyway (recorded in /provenance/continued_by)",
      store_path, theirs, mine);
}

void record_continuation(MPI_Comm communicator, const hdf5::File& file,
                         const std::string& previous_commit) {
  const hdf5::Group provenance = hdf5::Group::open(file, store_layout::provenance);
  std::string lines = hdf5::has_attribute(provenance, continued_attribute)
                          ? hdf5::read_string_attribute(provenance, continued_attribute) + "\n"
                          : std::string();
  lines += fmt::format("{} continued by {} at {}",
                       previous_commit.empty() ? "unrecorded" : previous_commit,
                       this_build_commit(), utc_now());
  mpi::broadcast(communicator, lines);  // rank 0's clock: every rank writes the same value
  hdf5::write_attribute(provenance, continued_attribute, lines);
}

}  // namespace orowan::engine
