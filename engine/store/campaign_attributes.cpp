#include "engine/store/campaign_attributes.hpp"

#include <cstdint>
#include <string>

#include "kernel/dislocation_core.hpp"
#include "store/store_layout.hpp"

namespace orowan::engine {

void write_campaign_attributes(const hdf5::Object& group, const Campaign& campaign) {
  namespace attribute = store_layout::campaign_attribute;
  const kernel::Material& material = campaign.material;
  hdf5::write_attribute(group, attribute::density, material.density);
  hdf5::write_attribute(group, attribute::diameter, material.diameter);
  hdf5::write_attribute(group, attribute::youngs_modulus, material.youngs_modulus);
  hdf5::write_attribute(group, attribute::poisson_ratio, material.poisson_ratio);

  const TimeStep& time_step = campaign.time_step;
  hdf5::write_attribute(group, attribute::time_step_max, time_step.max);
  hdf5::write_attribute(
      group, attribute::time_step_policy,
      std::string(time_step.policy == TimeStepPolicy::stable ? "stable" : "fixed"));
  hdf5::write_attribute(group, attribute::time_step_safety, time_step.safety);

  const Protocol& protocol = campaign.protocol;
  hdf5::write_attribute(group, attribute::relaxation_steps,
                        std::int64_t{protocol.relaxation_steps});
  hdf5::write_attribute(group, attribute::shear_steps, std::int64_t{protocol.shear_steps});
  hdf5::write_attribute(group, attribute::record_interval, std::int64_t{protocol.record_interval});
  hdf5::write_attribute(group, attribute::checkpoint_interval,
                        std::int64_t{protocol.checkpoint_interval});
  if (const auto& adaptive = protocol.adaptive_stop) {
    hdf5::write_attribute(group, attribute::target_relative_error, adaptive->target_relative_error);
    hdf5::write_attribute(group, attribute::min_strain, adaptive->min_strain);
    hdf5::write_attribute(group, attribute::check_interval, std::int64_t{adaptive->check_interval});
    hdf5::write_attribute(group, attribute::window_fraction, adaptive->window_fraction);
  }
  if (protocol.snapshot_interval) {
    hdf5::write_attribute(group, attribute::snapshot_interval,
                          std::int64_t{*protocol.snapshot_interval});
  }
  // Not a campaign setting: the kernel's definition of the core, for readers that find it again.
  hdf5::write_attribute(group, attribute::core_link_distance_over_b,
                        kernel::core_link_distance_over_b);
}

}  // namespace orowan::engine
