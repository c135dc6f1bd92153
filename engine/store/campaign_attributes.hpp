#pragma once
// The validated material and protocol of a campaign as attributes of /campaign
// (store/store_layout.hpp, docs/store.md): h5py and the reducer read them without parsing the
// YAML kept beside them.

#include "engine/campaign/campaign.hpp"
#include "hdf5/object.hpp"

namespace orowan::engine {

// Writes (or rewrites) the attributes on `campaign_group`. Collective through MPI-IO.
void write_campaign_attributes(const hdf5::Object& campaign_group, const Campaign& campaign);

}  // namespace orowan::engine
