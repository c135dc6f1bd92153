#pragma once
// The allowed range of every scene and shear parameter, written once. kernel::validate checks
// by it, the campaign parser reaches it through kernel::validate, the command line's validators
// are made from it (app/parameter_validators.hpp), and docs/campaigns.md quotes it (a test
// checks that the doc says the same).

#include <array>
#include <limits>
#include <string>
#include <string_view>

namespace orowan::kernel {

struct ParameterRange {
  std::string_view key;      // the YAML key (and the quantity's name in messages)
  std::string_view unit;     // SI unit, empty if dimensionless
  std::string_view meaning;  // what it is, for help texts
  double lower = -std::numeric_limits<double>::infinity();
  bool lower_closed = false;  // lower itself allowed
  double upper = std::numeric_limits<double>::infinity();
  bool upper_closed = false;

  bool contains(double value) const;
  // "in (0, 0.5)", "> 0", ">= 4": the form docs/campaigns.md uses.
  std::string interval() const;
  // "must be in (0, 0.5)" plus " [unit]" when there is one.
  std::string expectation() const;
};

namespace parameter {
constexpr double none = std::numeric_limits<double>::infinity();
inline constexpr ParameterRange density{"density", "kg/m^3", "particle density rho", 0.0, false};
inline constexpr ParameterRange diameter{"diameter", "m", "particle diameter d", 0.0, false};
inline constexpr ParameterRange youngs_modulus{"youngs_modulus", "Pa", "Young's modulus E", 0.0,
                                               false};
inline constexpr ParameterRange poisson_ratio{
    "poisson_ratio", "", "Poisson's ratio nu", -1.0, false, 0.5, false};
inline constexpr ParameterRange cells_x{"N_x", "", "columns of the lower half-crystal", 4.0, true};
inline constexpr ParameterRange rows{"N_y", "", "mobile rows (even: two equal half-crystals)", 2.0,
                                     true};
inline constexpr ParameterRange alpha{
    "alpha", "", "overlap of neighbours in units of d", 0.0, false, 0.5, false};
inline constexpr ParameterRange restitution{
    "restitution", "", "nominal restitution e of LAMMPS' tsuji damping", 0.0, false, 1.0, true};
inline constexpr ParameterRange friction{"friction", "", "particle friction mu_p", 0.0, true};
inline constexpr ParameterRange shear_rate{"shear_rate", "1/s", "shear rate (wall speed / H)", 0.0,
                                           true};
inline constexpr ParameterRange time_step{"time_step", "s", "time step dt", 0.0, false};
inline constexpr ParameterRange skin{"skin", "d", "neighbour-list skin in units of d", 0.0, false,
                                     1.0,    true};

inline constexpr std::array<const ParameterRange*, 12> all = {
    &density, &diameter,    &youngs_modulus, &poisson_ratio, &cells_x,   &rows,
    &alpha,   &restitution, &friction,       &shear_rate,    &time_step, &skin};
}  // namespace parameter

}  // namespace orowan::kernel
