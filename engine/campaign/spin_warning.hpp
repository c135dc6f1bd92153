#pragma once
// The warning of `orowan plan` and `orowan run` about frictional runs beyond the spin stability bound
// (engine/campaign/spin_stability.hpp), as a block for a person at a terminal: a header line,
// one bullet per (alpha, e) group, and the explanation wrapped, no line longer than
// `spin_warning_width` columns once the log's prefix ("[date time] [warning] ") is added.

#include <cstddef>
#include <string>

#include "engine/campaign/campaign.hpp"

namespace orowan::engine {

inline constexpr std::size_t spin_warning_width = 90;
// Columns of spdlog's default prefix "[2026-12-17 15:10:00.123] [warning] " on the first line.
inline constexpr std::size_t log_prefix_width = 36;

// The lines of the block joined by '\n' (no trailing newline); empty if no run is affected.
std::string spin_warning_block(const Campaign& campaign);

}  // namespace orowan::engine
