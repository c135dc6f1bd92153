#pragma once
// A campaign as one job of `orowan`, from the command line to the exit code: the checks made
// before MPI starts (a campaign that does not validate, a store that cannot be written: exit 2
// on every rank at once, no MPI job to abort), MPI, the farm (engine/farm/campaign_runner.hpp)
// and the mapping of its exceptions to exit codes (commands.hpp). `orowan run` runs the
// campaign of a file; `orowan simulate` one it writes itself.

#include <string>

#include "engine/farm/campaign_runner.hpp"

namespace orowan::app {

// How the job names its inputs in error messages.
struct JobInputNames {
  std::string store_option = "--store";  // the option that sets options.store_path
  // With options.campaign_text: where its errors are said to be (keys without file positions),
  // e.g. "orowan simulate".
  std::string generated_campaign;
};

int run_campaign_job(const engine::CampaignRunOptions& options, const JobInputNames& names = {});

}  // namespace orowan::app
