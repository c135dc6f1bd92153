#include "engine/store/lock_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <spdlog/spdlog.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

namespace orowan::engine {
namespace {

// Field 3 (state) and field 22 (start time after boot, clock ticks) of /proc/<pid>/stat, or
// nothing if there is no such process. The command name (field 2) may hold spaces: fields are
// counted after its closing parenthesis.
struct ProcessStatus {
  char state = '?';
  long long started = -1;
};

std::optional<ProcessStatus> process_status(long pid) {
  std::ifstream file(fmt::format("/proc/{}/stat", pid));
  std::string text;
  if (!file || !std::getline(file, text)) return std::nullopt;
  const std::size_t name_end = text.rfind(')');
  if (name_end == std::string::npos) return std::nullopt;
  std::istringstream fields(text.substr(name_end + 1));
  ProcessStatus status;
  fields >> status.state;
  std::string skipped;
  for (int field = 4; field < 22; ++field) fields >> skipped;
  fields >> status.started;
  return status;
}

std::string lock_text() {
  const std::optional<ProcessStatus> self = process_status(::getpid());
  return fmt::format("host {}\npid {}\nstarted {}\n", host_name(), ::getpid(),
                     self ? self->started : -1);
}

bool ours(const LockHolder& holder) {
  return holder.host == host_name() && holder.pid == static_cast<long>(::getpid());
}

// Creates the lock file exclusively; false if it exists already.
bool create_exclusively(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
  if (fd < 0) {
    if (errno == EEXIST) return false;
    throw std::runtime_error(
        fmt::format("cannot create the lock file '{}': {}", path, std::strerror(errno)));
  }
  const std::string text = lock_text();
  const bool written = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  ::fsync(fd);
  ::close(fd);
  if (!written) throw std::runtime_error(fmt::format("cannot write the lock file '{}'", path));
  return true;
}

}  // namespace

std::string host_name() {
  char name[256] = {};
  ::gethostname(name, sizeof name - 1);
  return name;
}

std::optional<LockHolder> read_lock_holder(const std::string& path) {
  std::ifstream file(path);
  if (!file) return std::nullopt;
  LockHolder holder;
  for (std::string key; file >> key;) {
    if (key == "host")
      file >> holder.host;
    else if (key == "pid")
      file >> holder.pid;
    else if (key == "started")
      file >> holder.started;
  }
  struct stat status {};
  if (::stat(path.c_str(), &status) == 0) {
    holder.heartbeat = std::chrono::system_clock::time_point(
        std::chrono::seconds(status.st_mtim.tv_sec) +
        std::chrono::duration_cast<std::chrono::system_clock::duration>(
            std::chrono::nanoseconds(status.st_mtim.tv_nsec)));
  }
  return holder;
}

bool lock_holder_alive(const LockHolder& holder, std::chrono::seconds stale_after) {
  if (holder.host == host_name()) {
    if (holder.pid <= 0) return false;
    if (::kill(static_cast<pid_t>(holder.pid), 0) != 0 && errno != EPERM) return false;
    // The pid exists; where /proc tells more, a zombie (killed, not yet reaped by its new
    // parent) or a younger process with a recycled pid does not hold the lock.
    const std::optional<ProcessStatus> status = process_status(holder.pid);
    if (!status) return true;
    if (status->state == 'Z' || status->state == 'X') return false;
    return holder.started < 0 || status->started == holder.started;
  }
  return std::chrono::system_clock::now() - holder.heartbeat < stale_after;
}

LockFile LockFile::acquire(const std::string& path, std::chrono::seconds stale_after) {
  LockFile lock(path);
  // Two attempts: the second after removing a stale lock.
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (create_exclusively(path)) {
      lock.held_ = true;
      lock.last_heartbeat_ = std::chrono::steady_clock::now();
      return lock;
    }
    const std::optional<LockHolder> holder = read_lock_holder(path);
    if (!holder) continue;  // released between our two calls: try again
    if (lock_holder_alive(*holder, stale_after)) {
      throw StoreBusy(fmt::format(
          "the store is in use: lock file '{}' is held by pid {} on host {} (a running `orowan "
          "run`). Wait for it to finish, or stop it; if that job is known to be dead, delete "
          "the lock file",
          path, holder->pid, holder->host));
    }
    spdlog::warn("taking over the stale lock '{}' of pid {} on host {} (no longer running)", path,
                 holder->pid, holder->host);
    ::unlink(path.c_str());
  }
  throw StoreBusy(fmt::format("cannot take the lock '{}': another process keeps taking it", path));
}

LockFile::LockFile(LockFile&& other) noexcept
    : path_(std::move(other.path_)),
      held_(std::exchange(other.held_, false)),
      last_heartbeat_(other.last_heartbeat_) {}

LockFile::~LockFile() {
  release();
}

void LockFile::heartbeat(std::chrono::seconds period) {
  if (!held_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_heartbeat_ < period) return;
  last_heartbeat_ = now;
  ::utimensat(AT_FDCWD, path_.c_str(), nullptr, 0);  // mtime = now
}

void LockFile::release() {
  if (!held_) return;
  held_ = false;
  const std::optional<LockHolder> holder = read_lock_holder(path_);
  if (holder && ours(*holder)) ::unlink(path_.c_str());
}

}  // namespace orowan::engine
