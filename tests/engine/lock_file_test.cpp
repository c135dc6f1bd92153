// The store's lock file (engine/store/lock_file.hpp): held locks refuse, stale ones are taken
// over, release removes only our own lock.

#include "engine/store/lock_file.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace orowan::engine {
namespace {

class LockFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (std::filesystem::temp_directory_path() /
             ("orowan_lock_test_" + std::to_string(::getpid()) + ".lock"))
                .string();
    std::filesystem::remove(path_);
  }
  void TearDown() override { std::filesystem::remove(path_); }
  void write_lock(const std::string& host, long pid) const {
    std::ofstream(path_) << "host " << host << "\npid " << pid << "\n";
  }
  std::string path_;
};

TEST_F(LockFileTest, NamesHostAndPidAndIsRemovedOnRelease) {
  {
    LockFile lock = LockFile::acquire(path_);
    const std::optional<LockHolder> holder = read_lock_holder(path_);
    ASSERT_TRUE(holder);
    EXPECT_EQ(holder->host, host_name());
    EXPECT_EQ(holder->pid, static_cast<long>(::getpid()));
    EXPECT_TRUE(lock_holder_alive(*holder));
  }
  EXPECT_FALSE(std::filesystem::exists(path_)) << "released when the lock goes away";
}

TEST_F(LockFileTest, LiveHolderOnThisHostRefuses) {
  write_lock(host_name(), ::getppid());  // our parent process is alive
  try {
    LockFile::acquire(path_);
    FAIL() << "a lock held by a live pid must refuse";
  } catch (const StoreBusy& error) {
    EXPECT_NE(std::string(error.what()).find(std::to_string(::getppid())), std::string::npos)
        << error.what();
  }
  EXPECT_TRUE(std::filesystem::exists(path_)) << "someone else's lock is left alone";
}

TEST_F(LockFileTest, DeadPidOnThisHostIsTakenOver) {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);  // `child` is now a pid without a process
  write_lock(host_name(), child);
  LockFile lock = LockFile::acquire(path_);
  EXPECT_EQ(read_lock_holder(path_)->pid, static_cast<long>(::getpid()));
}

TEST_F(LockFileTest, ZombieOrRecycledPidIsTakenOver) {
  // A killed process whose parent has not reaped it yet still has its pid (kill(pid, 0)
  // succeeds) but holds nothing.
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  for (int i = 0; i < 100 && std::filesystem::exists("/proc/" + std::to_string(child)); ++i) {
    std::ifstream stat("/proc/" + std::to_string(child) + "/stat");
    std::string pid, name, state;
    stat >> pid >> name >> state;
    if (state == "Z") break;
    ::usleep(10000);
  }
  write_lock(host_name(), child);
  EXPECT_FALSE(lock_holder_alive(*read_lock_holder(path_))) << "a zombie is dead";
  ::waitpid(child, nullptr, 0);

  // Our parent's pid, but with another start time: a later process that reuses the pid.
  std::ofstream(path_) << "host " << host_name() << "\npid " << ::getppid() << "\nstarted 1\n";
  EXPECT_FALSE(lock_holder_alive(*read_lock_holder(path_)));
  LockFile lock = LockFile::acquire(path_);
  EXPECT_EQ(read_lock_holder(path_)->pid, static_cast<long>(::getpid()));
  EXPECT_GT(read_lock_holder(path_)->started, 1) << "the lock records our start time";
}

TEST_F(LockFileTest, OtherHostLivesByHeartbeat) {
  write_lock("some-other-node", 12345);
  EXPECT_THROW(LockFile::acquire(path_), StoreBusy) << "fresh heartbeat: alive";
  LockFile lock = LockFile::acquire(path_, std::chrono::seconds(0));  // every heartbeat is old
  EXPECT_EQ(read_lock_holder(path_)->host, host_name());
}

}  // namespace
}  // namespace orowan::engine
