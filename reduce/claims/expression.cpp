#include "reduce/claims/expression.hpp"

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace orowan::reduce::claims {

namespace {

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

bool parse_number(const std::string& text, double& value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size();
}

}  // namespace

bool is_identifier(const std::string& text) {
  if (text.empty() || !(std::isalpha(static_cast<unsigned char>(text[0])) || text[0] == '_'))
    return false;
  for (const char c : text)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

Expression Expression::parse(const std::string& text) {
  Expression expression;
  expression.text_ = trimmed(text);
  if (expression.text_.empty())
    throw std::invalid_argument("empty expression: expected a column name");
  std::size_t start = 0;
  double sign = 1.0;  // +1 after '*' (and at the start), -1 after '/'
  while (start <= expression.text_.size()) {
    const std::size_t end = expression.text_.find_first_of("*/", start);
    const std::string part = trimmed(
        expression.text_.substr(start, end == std::string::npos ? std::string::npos : end - start));
    Factor factor;
    const std::size_t caret = part.find('^');
    const std::string base = trimmed(part.substr(0, caret));
    if (caret != std::string::npos && !parse_number(trimmed(part.substr(caret + 1)), factor.power))
      throw std::invalid_argument(
          fmt::format("'{}': in '{}', a power needs a number after '^'", expression.text_, part));
    factor.power *= sign;
    if (is_identifier(base)) {
      factor.column = base;
    } else if (!parse_number(base, factor.constant)) {
      throw std::invalid_argument(fmt::format(
          "'{}': '{}' is neither a column name nor a number (factors are separated by * or /)",
          expression.text_, base));
    }
    expression.factors_.push_back(factor);
    if (end == std::string::npos) break;
    sign = expression.text_[end] == '/' ? -1.0 : 1.0;
    start = end + 1;
  }
  return expression;
}

double Expression::evaluate(const RunRow& row) const {
  double value = 1.0;
  for (const Factor& factor : factors_) {
    const double base = factor.column.empty() ? factor.constant : row.number(factor.column);
    value *= factor.power == 1.0 ? base : std::pow(base, factor.power);
  }
  return value;
}

const std::string* Expression::single_column() const {
  if (factors_.size() == 1 && !factors_[0].column.empty() && factors_[0].power == 1.0)
    return &factors_[0].column;
  return nullptr;
}

std::vector<std::string> Expression::columns() const {
  std::vector<std::string> names;
  for (const Factor& factor : factors_)
    if (!factor.column.empty()) names.push_back(factor.column);
  return names;
}

}  // namespace orowan::reduce::claims
