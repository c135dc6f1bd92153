#pragma once
// When the `orowan run` that holds a store's lock started, from the lock file's process start
// time (clock ticks since boot, engine/store/lock_file.hpp) and the boot time of this machine
// (/proc/stat btime). Known only on the lock holder's host.

#include <ctime>
#include <optional>

#include "engine/store/lock_file.hpp"

namespace orowan::app {

std::optional<std::time_t> job_start_time(const engine::LockHolder& holder);

}  // namespace orowan::app
