#pragma once
// Stable identities of runs and campaigns.
//
// A run's id is the FNV-1a 64-bit hash (16 lower-case hex digits) of a canonical text that
// lists, one "key value" line each, every input its result depends on: the material, the
// scene, the protocol's step counts and (shear runs) the shear settings, numbers printed with
// %.17g (round-trip exact). The text does not mention the campaign's name, its file, its grid
// or the order of its lists, so the same run has the same id in every campaign that holds it:
// a campaign extended with new grid values keeps the ids of its old runs. The checkpoint
// interval is left out on purpose: a run resumed from a checkpoint ends bit-identical to one
// that ran straight through. The adaptive stopping settings (protocol.adaptive_stop) enter
// shear runs' texts, only when they are set: a fixed-length run keeps the id it always had,
// and runs that stop by another rule have other ids.
// Which material and protocol keys enter which text, under which name and in which order, is
// declared with each key (engine/campaign/campaign_keys.hpp: Identity).
// The first line names the text's version; change it (and only then) if a new input is added.

#include <cstdint>
#include <string>
#include <string_view>

#include "engine/campaign/campaign.hpp"
#include "kernel/scene.hpp"

namespace orowan::engine {

// FNV-1a, 64 bit (Fowler, Noll, Vo; offset basis 14695981039346656037, prime 1099511628211).
std::uint64_t fnv1a_64(std::string_view text);
std::string hex_digest(std::uint64_t hash);  // 16 lower-case hex digits

std::string relaxation_identity_text(const kernel::Scene& scene, const Protocol& protocol);
std::string shear_identity_text(const kernel::Scene& scene, const kernel::ShearSettings& shear,
                                const Protocol& protocol);

std::string relaxation_id(const kernel::Scene& scene, const Protocol& protocol);
std::string shear_id(const kernel::Scene& scene, const kernel::ShearSettings& shear,
                     const Protocol& protocol);

// The campaign's hash (the store's `campaign_hash`): name, material, time step, protocol and
// the grid's values as sets (sorted), so reordering a list or editing comments keeps it.
std::string campaign_identity_text(const Campaign& campaign);
std::string campaign_hash(const Campaign& campaign);

}  // namespace orowan::engine
