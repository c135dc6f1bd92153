#pragma once
// The current time as ISO 8601 UTC text, e.g. "2026-12-04T10:15:30Z" (provenance only).

#include <string>

namespace orowan::engine {

std::string utc_now();

}  // namespace orowan::engine
