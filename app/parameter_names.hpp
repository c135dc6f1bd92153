#pragma once
// The one name of each grid parameter is its key in the campaign file (shear_rate, friction,
// restitution, alpha, N_x, N_y): tables, CSV, JSON and the Python reader use it. The short
// names of the papers and of earlier versions (rate, mu_p, e) are accepted wherever a user
// types a parameter (`status --where`, `--by`, `simulate --mu_p`) as aliases.

#include <array>
#include <string>
#include <string_view>
#include <utility>

namespace orowan::app {

// {alias, campaign-file key}
inline constexpr std::array<std::pair<std::string_view, std::string_view>, 3> parameter_aliases = {
    {{"rate", "shear_rate"}, {"mu_p", "friction"}, {"e", "restitution"}}};

// The campaign-file key that `name` stands for (`name` itself if it is no alias).
inline std::string campaign_key(const std::string& name) {
  for (const auto& [alias, key] : parameter_aliases)
    if (name == alias) return std::string(key);
  return name;
}

}  // namespace orowan::app
