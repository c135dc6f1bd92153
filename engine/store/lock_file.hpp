#pragma once
// The store's lock: a small text file beside the store, `<store>.lock`, holding
//   host <name>\npid <pid>\nstarted <start time of that process, clock ticks since boot>\n
// Parallel HDF5 takes no file lock of its own, so this is what stops a second `orowan run` from
// writing a store that a campaign is writing.
//
// A lock is stale, and is taken over with a warning, when its holder is dead: on the same host
// its pid no longer runs (no such process, a zombie left by kill -9, or a later process that
// reuses the pid: its start time differs); on another host (a requeued Slurm job lands on another
// node) its heartbeat, the file's modification time, which the holder refreshes every few seconds,
// is older than `stale_after`. Taking a lock is create-exclusive (O_CREAT | O_EXCL), so two
// launches racing for a free lock cannot both win.

#include <chrono>
#include <optional>
#include <stdexcept>
#include <string>

namespace orowan::engine {

// The store is in use by a live process. what() names the lock file, host and pid.
struct StoreBusy : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct LockHolder {
  std::string host;
  long pid = 0;
  long long started = -1;  // start time of the process (Linux /proc), -1 if unknown
  std::chrono::system_clock::time_point heartbeat;
};

inline constexpr std::chrono::seconds default_lock_staleness{120};

// The holder named by the lock file at `path`, if there is one.
std::optional<LockHolder> read_lock_holder(const std::string& path);

// Whether the holder still runs: same host and its pid exists, or another host and its
// heartbeat is younger than `stale_after`.
bool lock_holder_alive(const LockHolder& holder,
                       std::chrono::seconds stale_after = default_lock_staleness);

// This machine's host name.
std::string host_name();

class LockFile {
 public:
  // Takes the lock at `path` for this process; throws StoreBusy if a live process holds it.
  static LockFile acquire(const std::string& path,
                          std::chrono::seconds stale_after = default_lock_staleness);

  LockFile(LockFile&& other) noexcept;
  LockFile& operator=(LockFile&&) = delete;
  LockFile(const LockFile&) = delete;
  ~LockFile();

  const std::string& path() const { return path_; }
  // Refreshes the heartbeat (at most once per `period`, so it may be called often).
  void heartbeat(std::chrono::seconds period = std::chrono::seconds(10));
  // Removes the lock if it is still ours.
  void release();

 private:
  explicit LockFile(std::string path) : path_(std::move(path)) {}
  std::string path_;
  bool held_ = false;
  std::chrono::steady_clock::time_point last_heartbeat_{};
};

}  // namespace orowan::engine
