#pragma once
// The keys of a campaign file, declared once: one table per YAML section (material, protocol,
// protocol.adaptive_stop, grid). Each entry names the key, what it is (the text of "missing"
// errors and of --help), the member it fills, the check of its value, how it enters the
// identities (run_identity.hpp), whether a stored campaign lets it change (campaign
// compatibility.hpp) and the /campaign attribute that holds it (store/store_layout.hpp).
// The reader (campaign.cpp), the identity texts, the comparison with a stored campaign, the
// /campaign attributes (engine/store/campaign_attributes.cpp) and `orowan simulate`'s options
// all walk these tables, so a key added here reaches all of them.
//
// The order of the entries is the order of the identity texts: reordering them changes every
// run id and campaign hash (tests/campaign/shipped_identities_test.cpp holds them).
// time_step (a number, or a map with a policy) is read and hashed by hand in campaign.cpp and
// run_identity.cpp: its fixed form must hash as it always did.

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <vector>

#include "engine/campaign/campaign.hpp"
#include "kernel/material.hpp"
#include "kernel/scene.hpp"
#include "store/store_layout.hpp"

namespace orowan::engine {

// Where a key's value enters (every key of the tables also enters the campaign hash).
enum class Identity {
  every_run,      // every run's id: relaxations and shear runs
  shear_runs,     // the ids of shear runs only
  campaign_only,  // the campaign hash only: it changes what is kept or when, not what is computed
};

// What a store's campaign lets a file change when it is run again on that store.
enum class OnResume {
  fixed,        // another value makes the file foreign to the store
  gain_values,  // grid lists: values may be added (an extension), none dropped
};

// The value a key holds when it is present (T itself, or the T of std::optional<T>).
template <class T>
struct present_value {
  using type = T;
  static constexpr bool optional = false;
};
template <class T>
struct present_value<std::optional<T>> {
  using type = T;
  static constexpr bool optional = true;
};

// What a value must be, or nothing if it is allowed; `protocol` holds the protocol keys read
// before it (record_interval is checked against shear_steps, check_interval against
// record_interval).
template <class T>
using KeyCheck = std::optional<std::string> (*)(const T& value, const Protocol& protocol);

// One key of a map section. T is double, long, std::optional<long> or std::optional<Section>
// of a nested section (adaptive_stop); optional keys may be left out.
template <class Section, class T>
struct Key {
  using Value = typename present_value<T>::type;
  static constexpr bool optional = present_value<T>::optional;
  static constexpr bool nested = std::is_class_v<Value>;

  std::string_view name;         // the YAML key
  std::string_view description;  // what it is and its range; nested: after the list of its keys
  T Section::*member;
  KeyCheck<Value> check = nullptr;  // none for nested sections (their keys check themselves)
  Identity identity = Identity::every_run;
  OnResume on_resume = OnResume::fixed;
  std::string_view identity_name = {};  // its name in identity texts ("" for nested sections)
  const char* attribute = nullptr;      // its /campaign attribute (nullptr for nested sections)
  std::string_view absent = {};         // optional keys: how a store's comparison shows absence
};

// One list of a grid (grid.<name>: a non-empty list of distinct values). A run's own value
// enters its id through its scene or shear settings (run_identity.cpp); the list enters the
// campaign hash as a set.
template <class T>
struct GridList {
  static constexpr bool optional = false;  // every grid map holds every list

  std::string_view name;
  std::string_view description;
  std::vector<T> Grid::*member;
  KeyCheck<T> check = nullptr;  // each element (sizes: their N_x and N_y, checked in the reader)
  OnResume on_resume = OnResume::gain_values;
};

// The kernel's complaint in `validate` (kernel::validate, kernel/scene.cpp, holds each range
// once) without its "name = value: " prefix (a campaign error names key and value itself), or
// nothing if the kernel accepts it.
std::optional<std::string> kernel_expectation(const std::function<void()>& validate);
// The same for one value, set into a default scene (time-step bound left out: campaign.cpp checks
// it against the whole grid) or default shear settings.
std::optional<std::string> kernel_scene_expectation(const std::function<void(kernel::Scene&)>& set);
std::optional<std::string> kernel_shear_expectation(
    const std::function<void(kernel::ShearSettings&)>& set);

namespace key_check {
template <double kernel::Material::*member>
std::optional<std::string> material(const double& value, const Protocol&) {
  return kernel_scene_expectation([&](kernel::Scene& scene) { scene.material.*member = value; });
}
std::optional<std::string> positive_steps(const long& value, const Protocol&);
std::optional<std::string> record_interval(const long& value, const Protocol& protocol);
std::optional<std::string> snapshot_interval(const long& value, const Protocol& protocol);
std::optional<std::string> target_relative_error(const double& value, const Protocol&);
std::optional<std::string> min_strain(const double& value, const Protocol&);
std::optional<std::string> check_interval(const long& value, const Protocol& protocol);
std::optional<std::string> window_fraction(const double& value, const Protocol&);
std::optional<std::string> alpha(const double& value, const Protocol&);
std::optional<std::string> restitution(const double& value, const Protocol&);
std::optional<std::string> shear_rate(const double& value, const Protocol&);
std::optional<std::string> friction(const double& value, const Protocol&);
std::optional<std::string> time_step(const double& value, const Protocol&);  // time_step(.max)
std::optional<std::string> time_step_safety(const double& value, const Protocol&);  // in (0, 1]
}  // namespace key_check

// material: (kernel/material.hpp; ranges: kernel/parameter_ranges.hpp)
inline const std::tuple material_keys{
    Key<kernel::Material, double>{.name = "density",
                                  .description = "rho [kg/m^3], > 0",
                                  .member = &kernel::Material::density,
                                  .check = key_check::material<&kernel::Material::density>,
                                  .identity_name = "density",
                                  .attribute = store_layout::campaign_attribute::density},
    Key<kernel::Material, double>{.name = "diameter",
                                  .description = "d [m], > 0",
                                  .member = &kernel::Material::diameter,
                                  .check = key_check::material<&kernel::Material::diameter>,
                                  .identity_name = "diameter",
                                  .attribute = store_layout::campaign_attribute::diameter},
    Key<kernel::Material, double>{.name = "youngs_modulus",
                                  .description = "E [Pa], > 0",
                                  .member = &kernel::Material::youngs_modulus,
                                  .check = key_check::material<&kernel::Material::youngs_modulus>,
                                  .identity_name = "youngs_modulus",
                                  .attribute = store_layout::campaign_attribute::youngs_modulus},
    Key<kernel::Material, double>{.name = "poisson_ratio",
                                  .description = "nu, in (-1, 0.5)",
                                  .member = &kernel::Material::poisson_ratio,
                                  .check = key_check::material<&kernel::Material::poisson_ratio>,
                                  .identity_name = "poisson_ratio",
                                  .attribute = store_layout::campaign_attribute::poisson_ratio},
};

// protocol.adaptive_stop: (engine/farm/stopping_rule.hpp). Where a run stops is part of its
// result, so the four settings enter shear runs' ids (only when set: fixed-length runs keep
// the ids they always had).
inline const std::tuple adaptive_stop_keys{
    Key<AdaptiveStop, double>{
        .name = "target_relative_error",
        .description = "the relative standard error of mu_b at which a run stops, in (0, 1)",
        .member = &AdaptiveStop::target_relative_error,
        .check = key_check::target_relative_error,
        .identity = Identity::shear_runs,
        .identity_name = "adaptive_target_relative_error",
        .attribute = store_layout::campaign_attribute::target_relative_error},
    Key<AdaptiveStop, double>{
        .name = "min_strain",
        .description = "the shear strain before which a run never stops, >= 0",
        .member = &AdaptiveStop::min_strain,
        .check = key_check::min_strain,
        .identity = Identity::shear_runs,
        .identity_name = "adaptive_min_strain",
        .attribute = store_layout::campaign_attribute::min_strain},
    Key<AdaptiveStop, long>{
        .name = "check_interval",
        .description = "steps between two stopping checks, a multiple of record_interval",
        .member = &AdaptiveStop::check_interval,
        .check = key_check::check_interval,
        .identity = Identity::shear_runs,
        .identity_name = "adaptive_check_interval",
        .attribute = store_layout::campaign_attribute::check_interval},
    Key<AdaptiveStop, double>{
        .name = "window_fraction",
        .description =
            "the final fraction of the series averaged (the reducer's --window), in (0, 1]",
        .member = &AdaptiveStop::window_fraction,
        .check = key_check::window_fraction,
        .identity = Identity::shear_runs,
        .identity_name = "adaptive_window_fraction",
        .attribute = store_layout::campaign_attribute::window_fraction},
};

// protocol: (engine/campaign/run_timing.hpp scales its step counts under the stable policy)
inline const std::tuple protocol_keys{
    Key<Protocol, long>{.name = "relaxation_steps",
                        .description = "steps of every relaxation (mu_p = 0), >= 1",
                        .member = &Protocol::relaxation_steps,
                        .check = key_check::positive_steps,
                        .identity = Identity::every_run,
                        .identity_name = "relaxation_steps",
                        .attribute = store_layout::campaign_attribute::relaxation_steps},
    Key<Protocol, long>{.name = "shear_steps",
                        .description = "steps of every shear run, >= 1",
                        .member = &Protocol::shear_steps,
                        .check = key_check::positive_steps,
                        .identity = Identity::shear_runs,
                        .identity_name = "shear_steps",
                        .attribute = store_layout::campaign_attribute::shear_steps},
    Key<Protocol, long>{
        .name = "record_interval",
        .description = "steps between two recorded observables, in [1, shear_steps]",
        .member = &Protocol::record_interval,
        .check = key_check::record_interval,
        .identity = Identity::shear_runs,
        .identity_name = "record_interval",
        .attribute = store_layout::campaign_attribute::record_interval},
    // A run resumed from a checkpoint ends bit-identical to one that ran straight through.
    Key<Protocol, long>{.name = "checkpoint_interval",
                        .description = "steps between two checkpoints of a running run, >= 1",
                        .member = &Protocol::checkpoint_interval,
                        .check = key_check::positive_steps,
                        .identity = Identity::campaign_only,
                        .identity_name = "checkpoint_interval",
                        .attribute = store_layout::campaign_attribute::checkpoint_interval},
    Key<Protocol, std::optional<AdaptiveStop>>{
        .name = "adaptive_stop",
        .description = "optional: without it every shear run takes shear_steps",
        .member = &Protocol::adaptive_stop,
        .identity = Identity::shear_runs,
        .absent = "none (fixed-length runs)"},
    // Snapshots change what is kept of a run, not what it computes; the store lays them out
    // by their interval when it is created.
    Key<Protocol, std::optional<long>>{
        .name = "snapshot_interval",
        .description = "steps between two stored configurations of a shear run, a multiple of "
                       "record_interval (optional: without it no snapshots are kept)",
        .member = &Protocol::snapshot_interval,
        .check = key_check::snapshot_interval,
        .identity = Identity::campaign_only,
        .identity_name = "snapshot_interval",
        .attribute = store_layout::campaign_attribute::snapshot_interval,
        .absent = "none (no snapshots)"},
};

// grid: (the product of these lists is a campaign's shear runs, engine/campaign/run_plan.cpp)
inline const std::tuple grid_lists{
    GridList<std::array<int, 2>>{
        .name = "sizes", .description = "a list of [N_x, N_y]", .member = &Grid::sizes},
    GridList<double>{.name = "alpha",
                     .description = "a list of overlaps in units of d",
                     .member = &Grid::alpha,
                     .check = key_check::alpha},
    GridList<double>{.name = "shear_rate",
                     .description = "a list of shear rates [1/s]",
                     .member = &Grid::shear_rate,
                     .check = key_check::shear_rate},
    GridList<double>{.name = "friction",
                     .description = "a list of friction coefficients mu_p",
                     .member = &Grid::friction,
                     .check = key_check::friction},
    GridList<double>{.name = "restitution",
                     .description = "a list of nominal restitution coefficients e",
                     .member = &Grid::restitution,
                     .check = key_check::restitution},
};

// The table of a nested section's keys.
inline const auto& keys_of(std::type_identity<AdaptiveStop>) {
  return adaptive_stop_keys;
}

// Calls `visit(key)` for every entry of `table`, in order.
template <class Table, class Visit>
void for_each_key(const Table& table, Visit&& visit) {
  std::apply([&](const auto&... key) { (visit(key), ...); }, table);
}

// "density, diameter, youngs_modulus, poisson_ratio": the keys of a table.
template <class Table>
std::string key_names(const Table& table) {
  std::string names;
  for_each_key(table, [&](const auto& key) {
    names += (names.empty() ? "" : ", ") + std::string(key.name);
  });
  return names;
}

}  // namespace orowan::engine
