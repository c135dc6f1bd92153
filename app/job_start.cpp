#include "app/job_start.hpp"

#include <unistd.h>

#include <fstream>
#include <string>

namespace orowan::app {
namespace {

std::optional<std::time_t> boot_time() {
  std::ifstream stat("/proc/stat");
  std::string key;
  while (stat >> key) {
    if (key == "btime") {
      long long seconds = 0;
      if (stat >> seconds) return static_cast<std::time_t>(seconds);
      return std::nullopt;
    }
    stat.ignore(1 << 20, '\n');
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::time_t> job_start_time(const engine::LockHolder& holder) {
  if (holder.started < 0 || holder.host != engine::host_name()) return std::nullopt;
  const std::optional<std::time_t> boot = boot_time();
  const long ticks_per_second = sysconf(_SC_CLK_TCK);
  if (!boot || ticks_per_second <= 0) return std::nullopt;
  return *boot + static_cast<std::time_t>(holder.started / ticks_per_second);
}

}  // namespace orowan::app
