#include "reduce/claims/claims_file.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace orowan::reduce::claims {

namespace {

// Typed access to the claims file with messages that point into it.
class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  std::string where(const YAML::Node& node) const {
    const YAML::Mark mark = node.Mark();
    if (mark.line < 0) return path_;
    return fmt::format("{}:{}:{}", path_, mark.line + 1, mark.column + 1);
  }
  [[noreturn]] void fail(const YAML::Node& node, const std::string& key,
                         const std::string& expected) const {
    std::string value;
    if (node.IsScalar()) value = fmt::format(": '{}'", node.Scalar());
    throw ClaimsFileError(fmt::format("{}: error: {}{}: {}", where(node), key, value, expected));
  }
  void keys(const YAML::Node& node, const std::string& key,
            const std::set<std::string>& allowed) const {
    if (!node.IsMap()) fail(node, key, "expected a map");
    for (const auto& entry : node) {
      const std::string name = entry.first.Scalar();
      if (!allowed.contains(name)) {
        std::string list;
        for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(entry.first, key.empty() ? name : key + "." + name,
             "unknown key: expected one of " + list);
      }
    }
  }
  double number(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar() || node.Tag() == "!") fail(node, key, "expected a number");
    try {
      std::size_t end = 0;
      const double value = std::stod(node.Scalar(), &end);
      if (end != node.Scalar().size()) throw std::invalid_argument("trailing text");
      return value;
    } catch (const std::exception&) {
      fail(node, key, "expected a number");
    }
  }
  std::vector<double> numbers(const YAML::Node& node, const std::string& key) const {
    if (node.IsScalar()) return {number(node, key)};
    if (!node.IsSequence() || node.size() == 0)
      fail(node, key, "expected a number or a non-empty list of numbers");
    std::vector<double> values;
    for (std::size_t i = 0; i < node.size(); ++i)
      values.push_back(number(node[i], fmt::format("{}[{}]", key, i)));
    return values;
  }
  std::string text(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar() || node.Scalar().empty()) fail(node, key, "expected text");
    return node.Scalar();
  }
  std::vector<std::string> texts(const YAML::Node& node, const std::string& key) const {
    if (node.IsScalar()) return {text(node, key)};
    if (!node.IsSequence() || node.size() == 0) fail(node, key, "expected a non-empty list");
    std::vector<std::string> values;
    for (std::size_t i = 0; i < node.size(); ++i)
      values.push_back(text(node[i], fmt::format("{}[{}]", key, i)));
    return values;
  }
  bool boolean(const YAML::Node& node, const std::string& key) const {
    const std::string value = text(node, key);
    if (value == "true") return true;
    if (value == "false") return false;
    fail(node, key, "expected true or false");
  }
  long whole(const YAML::Node& node, const std::string& key) const {
    const double value = number(node, key);
    if (value != static_cast<double>(static_cast<long>(value)) || value < 0)
      fail(node, key, "expected a whole number >= 0");
    return static_cast<long>(value);
  }
  Expression expression(const YAML::Node& node, const std::string& key) const {
    try {
      return Expression::parse(text(node, key));
    } catch (const std::invalid_argument& error) {
      fail(node, key, error.what());
    }
  }
  template <class Enum>
  Enum choice(const YAML::Node& node, const std::string& key,
              const std::vector<std::pair<std::string, Enum>>& options) const {
    const std::string value = text(node, key);
    std::string list;
    for (const auto& [name, option] : options) {
      if (name == value) return option;
      list += (list.empty() ? "" : ", ") + name;
    }
    fail(node, key, "expected one of " + list);
  }

 private:
  std::string path_;
};

// Any other key of a selection that is an identifier filters on the column of that name
// (alpha, shear_rate, friction, restitution, N_x, N_y, window, time_step, v_d_over_v_s, ...); a
// column no table has is an error when the claim is evaluated.
Selection read_selection(const Reader& reader, const YAML::Node& node, const std::string& key) {
  Selection selection;
  if (!node) return selection;
  if (!node.IsMap()) reader.fail(node, key, "expected a map of filters");
  for (const auto& entry : node) {
    const std::string name = entry.first.Scalar();
    const std::string at = key + "." + name;
    const YAML::Node& value = entry.second;
    if (name == "tables") {
      selection.tables = reader.texts(value, at);
    } else if (name == "valid") {
      selection.valid = reader.boolean(value, at);
    } else if (name == "regime") {
      selection.regime = reader.choice<RegimeFilter>(value, at,
                                                     {{"single", RegimeFilter::measured_single},
                                                      {"proxy", RegimeFilter::proxy_single},
                                                      {"any", RegimeFilter::any}});
    } else if (name == "lowest_rates") {
      selection.lowest_rates = static_cast<int>(reader.whole(value, at));
    } else if (name == "sizes") {
      if (!value.IsSequence() || value.size() == 0)
        reader.fail(value, at, "expected a list of [N_x, N_y]");
      for (std::size_t i = 0; i < value.size(); ++i) {
        const std::string element = fmt::format("{}[{}]", at, i);
        if (!value[i].IsSequence() || value[i].size() != 2)
          reader.fail(value[i], element, "expected [N_x, N_y]");
        selection.sizes.push_back({reader.whole(value[i][0], element + ".N_x"),
                                   reader.whole(value[i][1], element + ".N_y")});
      }
    } else if (is_identifier(name)) {
      ColumnFilter filter{name, {}, {}, {}};
      if (value.IsMap()) {
        reader.keys(value, at, {"min", "max"});
        if (value["min"]) filter.minimum = reader.number(value["min"], at + ".min");
        if (value["max"]) filter.maximum = reader.number(value["max"], at + ".max");
      } else {
        filter.values = reader.numbers(value, at);
      }
      selection.filters.push_back(filter);
    } else {
      reader.fail(entry.first, at,
                  "expected tables, valid, regime, lowest_rates, sizes or a column name");
    }
  }
  return selection;
}

StatisticSpec read_statistic(const Reader& reader, const YAML::Node& claim,
                             const std::string& key) {
  StatisticSpec spec;
  if (!claim["statistic"]) reader.fail(claim, key, "missing: every claim needs a statistic");
  const YAML::Node node = claim["statistic"];
  reader.keys(
      node, key,
      {"kind", "of", "numerator", "denominator", "model", "x", "y", "parameter", "weighted",
       "variable", "baselines", "group_by", "degree", "against", "match", "summary", "class"});
  if (!node["kind"]) reader.fail(node, key + ".kind", "missing");
  spec.kind = reader.choice<StatisticKind>(node["kind"], key + ".kind",
                                           {{"value", StatisticKind::value},
                                            {"ratio", StatisticKind::ratio},
                                            {"range", StatisticKind::range},
                                            {"fit", StatisticKind::fit},
                                            {"collapse", StatisticKind::collapse},
                                            {"paired", StatisticKind::paired},
                                            {"threshold", StatisticKind::threshold}});
  spec.of = node["of"] ? reader.expression(node["of"], key + ".of") : Expression::parse("mu_b");
  switch (spec.kind) {
    case StatisticKind::ratio:
      if (!node["numerator"] || !node["denominator"])
        reader.fail(node, key, "a ratio needs `numerator` and `denominator` selections");
      spec.numerator = read_selection(reader, node["numerator"], key + ".numerator");
      spec.denominator = read_selection(reader, node["denominator"], key + ".denominator");
      break;
    case StatisticKind::fit:
      if (!node["model"] || !node["parameter"])
        reader.fail(node, key, "a fit needs `model` and `parameter`");
      spec.model = reader.choice<FitModel>(node["model"], key + ".model",
                                           {{"linear", FitModel::linear},
                                            {"power", FitModel::power},
                                            {"empirical", FitModel::empirical}});
      spec.parameter = reader.text(node["parameter"], key + ".parameter");
      {
        const std::set<std::string> parameters =
            spec.model == FitModel::linear  ? std::set<std::string>{"intercept", "slope"}
            : spec.model == FitModel::power ? std::set<std::string>{"prefactor", "exponent"}
                                            : std::set<std::string>{"mu_0", "c_mu", "c_0", "c_1"};
        if (!parameters.contains(spec.parameter)) {
          std::string list;
          for (const std::string& p : parameters) list += (list.empty() ? "" : ", ") + p;
          reader.fail(node["parameter"], key + ".parameter", "expected one of " + list);
        }
      }
      if (spec.model != FitModel::empirical) {
        if (!node["x"]) reader.fail(node, key + ".x", "missing: the fit's variable");
        spec.x = reader.expression(node["x"], key + ".x");
      }
      spec.y = node["y"] ? reader.expression(node["y"], key + ".y") : Expression::parse("mu_b");
      if (node["weighted"]) spec.weighted = reader.boolean(node["weighted"], key + ".weighted");
      break;
    case StatisticKind::collapse:
      if (!node["variable"] || !node["baselines"])
        reader.fail(node, key, "a collapse needs `variable` and `baselines`");
      spec.variable = reader.expression(node["variable"], key + ".variable");
      for (const std::string& text : reader.texts(node["baselines"], key + ".baselines"))
        spec.baselines.push_back(Expression::parse(text));
      spec.group_by = node["group_by"] ? reader.texts(node["group_by"], key + ".group_by")
                                       : std::vector<std::string>{"friction", "restitution"};
      if (node["degree"])
        spec.degree = static_cast<int>(reader.whole(node["degree"], key + ".degree"));
      break;
    case StatisticKind::paired:
      if (!node["against"])
        reader.fail(node, key,
                    "a paired statistic needs `against` (a selection of the reference runs)");
      spec.against = read_selection(reader, node["against"], key + ".against");
      spec.match = node["match"] ? reader.texts(node["match"], key + ".match")
                                 : std::vector<std::string>{"id"};
      if (node["summary"])
        spec.summary_range = reader.choice<bool>(node["summary"], key + ".summary",
                                                 {{"max_abs", false}, {"range", true}});
      break;
    case StatisticKind::threshold:
      if (!node["class"]) reader.fail(node, key, "a threshold needs `class` (a 0/1 column)");
      spec.class_column = reader.text(node["class"], key + ".class");
      break;
    default:
      break;
  }
  return spec;
}

Expectation read_expectation(const Reader& reader, const YAML::Node& claim, const std::string& key,
                             StatisticKind kind) {
  Expectation study;
  if (!claim["study"]) reader.fail(claim, key, "missing: the study's value and the verdict rule");
  const YAML::Node node = claim["study"];
  reader.keys(node, key,
              {"value", "range", "below", "above", "inside", "better_than_baselines",
               "within_claim", "tolerance", "text"});
  int rules = 0;
  if (node["value"]) {
    study.kind = ExpectationKind::value;
    study.value = reader.number(node["value"], key + ".value");
    study.text = fmt::format("{:g}", study.value);
    ++rules;
  }
  if (node["range"]) {
    const std::vector<double> bounds = reader.numbers(node["range"], key + ".range");
    if (bounds.size() != 2 || bounds[0] > bounds[1])
      reader.fail(node["range"], key + ".range", "expected [low, high] with low <= high");
    study.kind = ExpectationKind::range;
    study.low = bounds[0];
    study.high = bounds[1];
    study.text = fmt::format("{:g} ... {:g}", study.low, study.high);
    ++rules;
  }
  if (node["below"] || node["above"]) {
    const bool below = static_cast<bool>(node["below"]);
    study.kind = below ? ExpectationKind::below : ExpectationKind::above;
    study.value =
        reader.number(node[below ? "below" : "above"], key + (below ? ".below" : ".above"));
    study.text = fmt::format("{} {:g}", below ? "<" : ">", study.value);
    ++rules;
  }
  if (node["inside"]) {
    study.kind = ExpectationKind::inside;
    study.value = reader.number(node["inside"], key + ".inside");
    study.text = fmt::format("{:g}", study.value);
    ++rules;
  }
  if (node["within_claim"]) {
    study.kind = ExpectationKind::within_claim;
    study.claim = reader.text(node["within_claim"], key + ".within_claim");
    study.text = "as claim " + study.claim;
    ++rules;
  }
  if (node["better_than_baselines"]) {
    if (!reader.boolean(node["better_than_baselines"], key + ".better_than_baselines") ||
        kind != StatisticKind::collapse)
      reader.fail(node["better_than_baselines"], key + ".better_than_baselines",
                  "is a rule of collapse statistics, written `better_than_baselines: true`");
    study.kind = ExpectationKind::better_than_baselines;
    study.text = "Q below every baseline's";
    ++rules;
  }
  if (rules != 1)
    reader.fail(
        node, key,
        "expected exactly one rule: value, range, below, above, inside, better_than_baselines or "
        "within_claim");
  if (node["tolerance"]) {
    reader.keys(node["tolerance"], key + ".tolerance", {"errors", "relative"});
    if (node["tolerance"]["errors"])
      study.tolerance_errors =
          reader.number(node["tolerance"]["errors"], key + ".tolerance.errors");
    if (node["tolerance"]["relative"])
      study.tolerance_relative =
          reader.number(node["tolerance"]["relative"], key + ".tolerance.relative");
  }
  if (node["text"]) study.text = reader.text(node["text"], key + ".text");
  return study;
}

}  // namespace

std::vector<Claim> parse_claims(const std::string& text, const std::string& path) {
  const Reader reader(path);
  YAML::Node document;
  try {
    document = YAML::Load(text);
  } catch (const YAML::Exception& error) {
    throw ClaimsFileError(fmt::format("{}:{}:{}: error: {}", path, error.mark.line + 1,
                                      error.mark.column + 1, error.msg));
  }
  reader.keys(document, "", {"claims"});
  const YAML::Node list = document["claims"];
  if (!list || !list.IsSequence() || list.size() == 0)
    reader.fail(list ? list : document, "claims", "expected a non-empty list of claims");
  std::vector<Claim> claims;
  std::set<std::string> ids;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node node = list[i];
    const std::string key = fmt::format("claims[{}]", i);
    reader.keys(node, key, {"id", "statement", "select", "statistic", "study", "requires"});
    Claim claim;
    if (!node["id"] || !node["statement"])
      reader.fail(node, key, "every claim needs `id` and `statement`");
    claim.id = reader.text(node["id"], key + ".id");
    if (!ids.insert(claim.id).second)
      reader.fail(node["id"], key + ".id", "repeats an earlier claim's id");
    claim.statement = reader.text(node["statement"], key + ".statement");
    claim.location = reader.where(node);
    claim.selection = read_selection(reader, node["select"], key + ".select");
    claim.statistic = read_statistic(reader, node, key + ".statistic");
    claim.study = read_expectation(reader, node, key + ".study", claim.statistic.kind);
    if (claim.study.kind == ExpectationKind::within_claim && !ids.contains(claim.study.claim))
      reader.fail(node["study"]["within_claim"], key + ".study.within_claim",
                  "names no earlier claim (a claim refers only to claims above it)");
    if (const YAML::Node requirement_node = node["requires"]) {
      reader.keys(requirement_node, key + ".requires", {"distinct", "rows"});
      if (requirement_node["rows"])
        claim.requirements.rows =
            static_cast<int>(reader.whole(requirement_node["rows"], key + ".requires.rows"));
      if (const YAML::Node distinct = requirement_node["distinct"]) {
        if (!distinct.IsMap())
          reader.fail(distinct, key + ".requires.distinct", "expected a map column: count");
        for (const auto& entry : distinct)
          claim.requirements.distinct.emplace_back(
              entry.first.Scalar(),
              static_cast<int>(
                  reader.whole(entry.second, key + ".requires.distinct." + entry.first.Scalar())));
      }
    }
    claims.push_back(std::move(claim));
  }
  return claims;
}

std::vector<Claim> read_claims_file(const std::string& path) {
  std::ifstream stream(path);
  if (!stream) throw ClaimsFileError(fmt::format("{}: error: cannot be read", path));
  std::ostringstream text;
  text << stream.rdbuf();
  return parse_claims(text.str(), path);
}

}  // namespace orowan::reduce::claims
