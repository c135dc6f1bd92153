#pragma once
// A variable of a claim: a product of powers of reduced-table columns and numbers, written in
// the claims file as text, e.g.
//   mu_b                                    a column
//   kappa * alpha^0.5 * v_d_over_v_s        the damping variable of the empirical law
//   mu_b / friction                         a ratio
// Factors are separated by '*' or '/', each `name`, `name^p` or a number; names are columns
// of the reduced table (docs/reduce.md). Enough for the study's variables without a general
// expression language; a claim needing more adds a column to its table.

#include <string>
#include <vector>

#include "reduce/claims/run_table.hpp"

namespace orowan::reduce::claims {

// A column name: a letter or '_', then letters, digits or '_'.
bool is_identifier(const std::string& text);

class Expression {
 public:
  Expression() = default;  // empty: a claim that does not use this variable
  // Throws std::invalid_argument with what is wrong ("'kappa ^': a power needs a number").
  static Expression parse(const std::string& text);

  double evaluate(const RunRow& row) const;
  const std::string& text() const { return text_; }
  bool empty() const { return factors_.empty(); }
  // The single column this expression is, if it is one (for its `<column>_error`).
  const std::string* single_column() const;
  std::vector<std::string> columns() const;

 private:
  struct Factor {
    std::string column;  // empty: a constant
    double constant = 1.0;
    double power = 1.0;  // -power for a divisor
  };
  std::string text_;
  std::vector<Factor> factors_;
};

}  // namespace orowan::reduce::claims
