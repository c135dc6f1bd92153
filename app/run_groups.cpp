#include "app/run_groups.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <stdexcept>

#include "app/parameter_names.hpp"

namespace orowan::app {
namespace {

// What a relaxation holds in a shear-only column of the key (sorts before every rate).
constexpr double no_value = -1.0;

void add_key(const StoreRuns& runs, std::size_t row, const std::string& axis,
             std::vector<double>& key) {
  const bool shear = runs.shear(row);
  if (axis == "size") {
    key.push_back(static_cast<double>(runs.cells_x[row]));
    key.push_back(static_cast<double>(runs.rows[row]));
  } else if (axis == "alpha") {
    key.push_back(runs.alpha[row]);
  } else if (axis == "restitution") {
    key.push_back(runs.restitution[row]);
  } else if (axis == "shear_rate") {
    key.push_back(shear ? runs.shear_rate[row] : no_value);
  } else if (axis == "friction") {
    key.push_back(shear ? runs.friction[row] : no_value);
  } else {
    key.push_back(static_cast<double>(runs.kind[row]));
  }
}

std::vector<std::string> labels_of(const std::vector<double>& key,
                                   const std::vector<std::string>& axes) {
  std::vector<std::string> labels;
  std::size_t k = 0;
  for (const std::string& axis : axes) {
    if (axis == "size") {
      labels.push_back(fmt::format("{:g}", key[k++]));
      labels.push_back(fmt::format("{:g}", key[k++]));
    } else if (axis == "kind") {
      labels.push_back(key[k++] == 1.0 ? "shear" : "relaxation");
    } else {
      const double value = key[k++];
      labels.push_back(value == no_value ? "-" : fmt::format("{:g}", value));
    }
  }
  return labels;
}

}  // namespace

RunState state_of(const engine::RunRecord& record) {
  switch (record.status) {
    case engine::RunStatus::pending:
      return RunState::pending;
    case engine::RunStatus::running:
      return RunState::running;
    case engine::RunStatus::done:
      return record.stop_reason == "converged" ? RunState::converged : RunState::done;
    case engine::RunStatus::failed:
      return RunState::failed;
  }
  return RunState::failed;
}

std::vector<std::string> parse_group_axes(const std::string& text) {
  std::vector<std::string> axes;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t comma = std::min(text.find(',', begin), text.size());
    const std::string axis = campaign_key(text.substr(begin, comma - begin));
    if (std::find(group_axes.begin(), group_axes.end(), axis) == group_axes.end()) {
      throw std::invalid_argument(fmt::format(
          "{}: unknown axis '{}': expected a comma-separated list of size, alpha, restitution, "
          "shear_rate, friction, kind (or the aliases rate, mu_p, e)",
          text, axis));
    }
    if (std::find(axes.begin(), axes.end(), axis) != axes.end()) {
      throw std::invalid_argument(fmt::format("{}: axis '{}' given twice", text, axis));
    }
    axes.push_back(axis);
    begin = comma + 1;
  }
  return axes;
}

std::vector<std::string> key_titles(const std::vector<std::string>& axes) {
  std::vector<std::string> titles;
  for (const std::string& axis : axes) {
    if (axis == "size") {
      titles.insert(titles.end(), {"N_x", "N_y"});
    } else {
      titles.push_back(axis);
    }
  }
  return titles;
}

std::vector<RunGroup> group_runs(const StoreRuns& runs, const std::vector<std::size_t>& rows,
                                 const std::vector<std::string>& axes) {
  std::map<std::vector<double>, RunGroup> groups;
  for (const std::size_t row : rows) {
    std::vector<double> key;
    for (const std::string& axis : axes) add_key(runs, row, axis, key);
    RunGroup& group = groups[key];
    ++group.runs;
    ++group.counts[static_cast<std::size_t>(state_of(runs.records[row]))];
    const double planned = runs.planned_particle_steps(row);
    group.particle_steps += planned;
    group.finished_particle_steps += planned - runs.remaining_particle_steps(row);
  }
  std::vector<RunGroup> sorted;
  for (auto& [key, group] : groups) {
    group.key = key;
    group.labels = labels_of(key, axes);
    sorted.push_back(std::move(group));
  }
  return sorted;
}

RunGroup total_of(const std::vector<RunGroup>& groups) {
  RunGroup total;
  for (const RunGroup& group : groups) {
    total.runs += group.runs;
    for (std::size_t s = 0; s < state_count; ++s) total.counts[s] += group.counts[s];
    total.particle_steps += group.particle_steps;
    total.finished_particle_steps += group.finished_particle_steps;
  }
  return total;
}

}  // namespace orowan::app
