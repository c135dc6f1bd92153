// write_reduction and write_csv of reduction.hpp.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <stdexcept>

#include "hdf5/dataset.hpp"
#include "hdf5/file.hpp"
#include "hdf5/link.hpp"
#include "hdf5/property_list.hpp"
#include "reduce/reduced_columns.hpp"
#include "reduce/reduction.hpp"
#include "store/store_layout.hpp"

namespace orowan::reduce {

namespace {

// The cells of one column, one per run, as `T`.
template <class T>
std::vector<T> values_of(const std::vector<ReducedRun>& runs, const ReducedColumn& column) {
  std::vector<T> values;
  values.reserve(runs.size());
  for (const ReducedRun& run : runs) values.push_back(std::get<T>(column.cell(run)));
  return values;
}

void write_column(const hdf5::Group& group, const ReducedColumn& column,
                  const std::vector<ReducedRun>& runs) {
  const std::string name = column.name();
  switch (column.description.type) {
    case store_schema::Type::string: {
      // Fixed-length strings as wide as the longest value (ids: 16; validity reasons: long).
      const std::vector<std::string> values = values_of<std::string>(runs, column);
      std::size_t width = store_layout::id_width;
      for (const std::string& value : values) width = std::max(width, value.size());
      const hdf5::Dataset dataset = hdf5::create_string_column(group, name, runs.size(), width);
      if (!runs.empty()) dataset.write_strings(0, values);
      break;
    }
    case store_schema::Type::int8: {
      std::vector<std::int8_t> flags;
      for (const bool flag : values_of<bool>(runs, column)) flags.push_back(flag ? 1 : 0);
      hdf5::write_vector<std::int8_t>(group, name, flags);
      break;
    }
    case store_schema::Type::int64:
      hdf5::write_vector<std::int64_t>(group, name, values_of<std::int64_t>(runs, column));
      break;
    case store_schema::Type::float64:
      hdf5::write_vector<double>(group, name, values_of<double>(runs, column));
      break;
  }
  const hdf5::Dataset dataset = hdf5::Dataset::open(group, name);
  // The table's first labels, kept for the readers written against them: `unit` ("" for
  // dimensionless) and `meaning`; then the store's (store/store_schema.hpp), as on every
  // dataset of the store.
  const store_schema::Dataset& description = column.description;
  const std::string unit = description.units == "1" ? "" : std::string(description.units);
  hdf5::write_attribute(dataset, "unit", unit);
  hdf5::write_attribute(dataset, "meaning", std::string(description.description));
  hdf5::write_attribute(dataset, "units", std::string(description.units));
  hdf5::write_attribute(dataset, "long_name", std::string(description.long_name));
  hdf5::write_attribute(dataset, "description", std::string(description.description));
}

void write_fit_attributes(const hdf5::Group& group, const Reduction& reduction) {
  const auto flag = [](bool value) { return static_cast<std::int64_t>(value ? 1 : 0); };
  const ReductionOptions& options = reduction.options;
  hdf5::write_attribute(group, "window_fraction", options.settings.window_fraction);
  hdf5::write_attribute(group, "regime_threshold", options.settings.regime_threshold);
  hdf5::write_attribute(group, "collapse_degree",
                        static_cast<std::int64_t>(options.collapse_degree));

  const PlateauFit& plateau = reduction.plateau;
  hdf5::write_attribute(group, "plateau_determined", flag(plateau.determined));
  hdf5::write_attribute(group, "plateau_reason", plateau.reason);
  hdf5::write_attribute(group, "plateau_subset", plateau.subset);
  hdf5::write_attribute(group, "plateau_shear_rate", plateau.shear_rate);
  hdf5::write_attribute(group, "plateau_run_count", static_cast<std::int64_t>(plateau.run_count));
  hdf5::write_attribute(group, "plateau_weighted", flag(plateau.weighted));
  hdf5::write_attribute(group, "plateau_mu_0", plateau.mu_0);
  hdf5::write_attribute(group, "plateau_mu_0_error", plateau.mu_0_error);
  hdf5::write_attribute(group, "plateau_c", plateau.slope);
  hdf5::write_attribute(group, "plateau_c_error", plateau.slope_error);
  hdf5::write_attribute(group, "plateau_residual_rms", plateau.residual_rms);
  hdf5::write_attribute(group, "study_plateau_mu_0", study_plateau_mu_0);
  hdf5::write_attribute(group, "study_plateau_c", study_plateau_slope);

  const EmpiricalFit& empirical = reduction.empirical;
  hdf5::write_attribute(group, "empirical_converged", flag(empirical.converged));
  hdf5::write_attribute(group, "empirical_status", empirical.status);
  hdf5::write_attribute(group, "empirical_run_count",
                        static_cast<std::int64_t>(empirical.run_count));
  for (std::size_t k = 0; k < EmpiricalModel::names.size(); ++k) {
    const std::string name = EmpiricalModel::names[k];
    hdf5::write_attribute(group, "empirical_" + name, empirical.model.parameters[k]);
    hdf5::write_attribute(group, "empirical_" + name + "_error", empirical.errors[k]);
    hdf5::write_attribute(group, "empirical_" + name + "_determined",
                          flag(empirical.determined[k]));
    hdf5::write_attribute(group, "study_" + name, EmpiricalModel::study[k]);
  }
  hdf5::write_attribute(group, "empirical_log_residual_rms", empirical.log_residual_rms);

  const auto write_collapse = [&](const std::string& prefix, const CollapseQuality& collapse) {
    hdf5::write_attribute(group, prefix + "_determined", flag(collapse.determined));
    hdf5::write_attribute(group, prefix + "_quality",
                          collapse.determined ? collapse.quality : std::nan(""));
    hdf5::write_attribute(group, prefix + "_run_count",
                          static_cast<std::int64_t>(collapse.run_count));
    hdf5::write_attribute(group, prefix + "_group_count",
                          static_cast<std::int64_t>(collapse.group_count));
    hdf5::write_attribute(group, prefix + "_residual_standard_deviation",
                          collapse.residual_standard_deviation);
  };
  write_collapse("collapse_v_d_over_v_s", reduction.collapse_velocity_ratio);
  write_collapse("collapse_inertial_number", reduction.collapse_inertial);
}

// CSV field: numbers with full precision (round-trip); strings as they are unless they hold a
// comma or a quote, which are quoted as RFC 4180 says (validity reasons do).
template <class T>
std::string csv_field(const T& value) {
  if constexpr (std::is_same_v<T, std::string>) {
    if (value.find_first_of(",\"\n") == std::string::npos) return value;
    std::string quoted = "\"";
    for (const char c : value) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
  } else if constexpr (std::is_same_v<T, bool>)
    return value ? "1" : "0";
  else
    return fmt::format("{}", value);
}

}  // namespace

void write_reduction(const std::string& store_path, const Reduction& reduction) {
  const hdf5::File file =
      hdf5::File::open(store_path, hdf5::File::Mode::read_write, hdf5::serial_file_access());
  remove_if_exists(file, store_layout::reduced);
  const hdf5::Group group = hdf5::Group::create(file, store_layout::reduced);
  for (const ReducedColumn& column : reduced_columns()) write_column(group, column, reduction.runs);
  write_fit_attributes(group, reduction);
  file.flush();
}

void write_csv(const std::string& path, const std::vector<ReducedRun>& runs) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(fmt::format("{}: cannot open for writing", path));
  const std::vector<ReducedColumn>& columns = reduced_columns();
  for (std::size_t c = 0; c < columns.size(); ++c) out << (c ? "," : "") << columns[c].name();
  out << '\n';
  for (const ReducedRun& run : runs) {
    for (std::size_t c = 0; c < columns.size(); ++c)
      out << (c ? "," : "")
          << std::visit([](const auto& value) { return csv_field(value); }, columns[c].cell(run));
    out << '\n';
  }
  if (!out) throw std::runtime_error(fmt::format("{}: write failed", path));
}

std::string csv_units_path(const std::string& csv_path) {
  const std::string suffix = ".csv";
  const bool csv = csv_path.size() > suffix.size() &&
                   csv_path.compare(csv_path.size() - suffix.size(), suffix.size(), suffix) == 0;
  return (csv ? csv_path.substr(0, csv_path.size() - suffix.size()) : csv_path) + ".units.csv";
}

void write_csv_units(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(fmt::format("{}: cannot open for writing", path));
  const auto quoted = [](std::string text) {
    std::string escaped;
    for (const char c : text) escaped += c == '"' ? std::string("\"\"") : std::string(1, c);
    return '"' + escaped + '"';
  };
  out << "column,units,description\n";
  for (const ReducedColumn& column : reduced_columns()) {
    out << column.name() << ',' << column.description.units << ','
        << quoted(std::string(column.description.description)) << '\n';
  }
  if (!out) throw std::runtime_error(fmt::format("{}: write failed", path));
}

}  // namespace orowan::reduce
