#include "engine/campaign/campaign_keys.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace orowan::engine {
namespace {

// A number in the open interval (low, high), or (low, high] if `high_included`.
std::optional<std::string> within(double value, double low, double high, bool high_included) {
  if (value > low && (value < high || (high_included && value == high))) return std::nullopt;
  return fmt::format("must be in ({}, {}{}", low, high, high_included ? "]" : ")");
}

}  // namespace

std::optional<std::string> kernel_expectation(const std::function<void()>& validate) {
  try {
    validate();
  } catch (const std::invalid_argument& error) {
    const std::string_view message = error.what();
    const std::size_t colon = message.find(": ");
    return std::string(colon == std::string_view::npos ? message : message.substr(colon + 2));
  }
  return std::nullopt;
}

std::optional<std::string> kernel_scene_expectation(
    const std::function<void(kernel::Scene&)>& set) {
  return kernel_expectation([&] {
    kernel::Scene scene;
    set(scene);
    kernel::validate(scene, /*allow_unstable_time_step=*/true);
  });
}

std::optional<std::string> kernel_shear_expectation(
    const std::function<void(kernel::ShearSettings&)>& set) {
  return kernel_expectation([&] {
    kernel::ShearSettings settings;
    set(settings);
    kernel::validate(settings);
  });
}

namespace key_check {

std::optional<std::string> positive_steps(const long& value, const Protocol&) {
  if (value >= 1) return std::nullopt;
  return "must be >= 1";
}

std::optional<std::string> record_interval(const long& value, const Protocol& protocol) {
  if (value >= 1 && value <= protocol.shear_steps) return std::nullopt;
  return fmt::format(
      "must be in [1, protocol.shear_steps = {}] (every shear run records at least once)",
      protocol.shear_steps);
}

std::optional<std::string> snapshot_interval(const long& value, const Protocol& protocol) {
  if (value >= 1 && value % protocol.record_interval == 0 && value <= protocol.shear_steps)
    return std::nullopt;
  return fmt::format(
      "must be a positive multiple of protocol.record_interval = {}, at most "
      "protocol.shear_steps = {} (a snapshot falls on a recorded step)",
      protocol.record_interval, protocol.shear_steps);
}

std::optional<std::string> target_relative_error(const double& value, const Protocol&) {
  return within(value, 0.0, 1.0, /*high_included=*/false);
}

std::optional<std::string> min_strain(const double& value, const Protocol&) {
  if (value >= 0.0) return std::nullopt;
  return "must be >= 0";
}

std::optional<std::string> check_interval(const long& value, const Protocol& protocol) {
  if (value >= 1 && value % protocol.record_interval == 0) return std::nullopt;
  return fmt::format(
      "must be a positive multiple of protocol.record_interval = {} (checks read the "
      "recorded series)",
      protocol.record_interval);
}

std::optional<std::string> window_fraction(const double& value, const Protocol&) {
  return within(value, 0.0, 1.0, /*high_included=*/true);
}

std::optional<std::string> alpha(const double& value, const Protocol&) {
  return kernel_scene_expectation([&](kernel::Scene& scene) { scene.shape.alpha = value; });
}

std::optional<std::string> restitution(const double& value, const Protocol&) {
  return kernel_scene_expectation([&](kernel::Scene& scene) { scene.restitution = value; });
}

std::optional<std::string> shear_rate(const double& value, const Protocol&) {
  return kernel_shear_expectation([&](kernel::ShearSettings& shear) { shear.shear_rate = value; });
}

std::optional<std::string> friction(const double& value, const Protocol&) {
  return kernel_shear_expectation([&](kernel::ShearSettings& shear) { shear.friction = value; });
}

std::optional<std::string> time_step(const double& value, const Protocol&) {
  return kernel_scene_expectation([&](kernel::Scene& scene) { scene.time_step = value; });
}

std::optional<std::string> time_step_safety(const double& value, const Protocol&) {
  return within(value, 0.0, 1.0, /*high_included=*/true);
}

}  // namespace key_check
}  // namespace orowan::engine
