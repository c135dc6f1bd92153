#include "engine/store/campaign_attributes.hpp"

#include <cstdint>
#include <string>

#include "engine/campaign/campaign_keys.hpp"
#include "kernel/dislocation_core.hpp"
#include "store/store_layout.hpp"

namespace orowan::engine {
namespace {

void write_value(const hdf5::Object& group, const char* name, double value) {
  hdf5::write_attribute(group, name, value);
}
void write_value(const hdf5::Object& group, const char* name, long value) {
  hdf5::write_attribute(group, name, std::int64_t{value});
}

// Every key of `table` under its attribute name; optional keys (and nested sections) only
// when set.
template <class Table, class Section>
void write_keys(const hdf5::Object& group, const Table& table, const Section& section) {
  for_each_key(table, [&](const auto& key) {
    using Key = std::decay_t<decltype(key)>;
    const auto& value = section.*key.member;
    if constexpr (Key::optional) {
      if (!value) return;
      if constexpr (Key::nested) {
        write_keys(group, keys_of(std::type_identity<typename Key::Value>{}), *value);
      } else {
        write_value(group, key.attribute, *value);
      }
    } else {
      write_value(group, key.attribute, value);
    }
  });
}

}  // namespace

void write_campaign_attributes(const hdf5::Object& group, const Campaign& campaign) {
  namespace attribute = store_layout::campaign_attribute;
  write_keys(group, material_keys, campaign.material);

  const TimeStep& time_step = campaign.time_step;
  hdf5::write_attribute(group, attribute::time_step_max, time_step.max);
  hdf5::write_attribute(
      group, attribute::time_step_policy,
      std::string(time_step.policy == TimeStepPolicy::stable ? "stable" : "fixed"));
  hdf5::write_attribute(group, attribute::time_step_safety, time_step.safety);

  write_keys(group, protocol_keys, campaign.protocol);
  // Not a campaign setting: the kernel's definition of the core, for readers that find it again.
  hdf5::write_attribute(group, attribute::core_link_distance_over_b,
                        kernel::core_link_distance_over_b);
}

}  // namespace orowan::engine
