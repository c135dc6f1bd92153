#include "reduced_columns.hpp"

#include <limits>
#include <string_view>

namespace orowan::reduce {
namespace {

using store_schema::Type;

// The store type of a column of `member`.
Type type_of(const ColumnMember& member) {
  return std::visit(
      [](const auto& alternative) {
        using M = std::remove_cvref_t<decltype(alternative)>;
        if constexpr (std::is_same_v<M, SteadyPart>) {
          switch (alternative.part) {
            case SteadyPart::block_size:
              return Type::int64;
            case SteadyPart::reliable:
              return Type::int8;
            default:
              return Type::float64;
          }
        } else if constexpr (std::is_same_v<M, std::string ReducedRun::*>) {
          return Type::string;
        } else if constexpr (std::is_same_v<M, std::int64_t ReducedRun::*>) {
          return Type::int64;
        } else if constexpr (std::is_same_v<M, bool ReducedRun::*>) {
          return Type::int8;
        } else {
          return Type::float64;
        }
      },
      member);
}

// A column described as a store dataset: `meaning` is its long_name and its description; the
// reduced table is written in full, so the fill value is never seen.
ReducedColumn column(std::string_view name, std::string_view units, std::string_view meaning,
                     ColumnMember member) {
  const double fill = std::numeric_limits<double>::quiet_NaN();
  return {{name, type_of(member), 0, fill, units, meaning, meaning}, member};
}

}  // namespace

ReducedCell ReducedColumn::cell(const ReducedRun& run) const {
  return std::visit(
      [&](const auto& alternative) -> ReducedCell {
        using M = std::remove_cvref_t<decltype(alternative)>;
        if constexpr (std::is_same_v<M, SteadyPart>) {
          const stats::SteadyValue& value = run.*alternative.quantity;
          switch (alternative.part) {
            case SteadyPart::mean:
              return value.mean;
            case SteadyPart::error:
              return value.error;
            case SteadyPart::block_size:
              return static_cast<std::int64_t>(value.block_size);
            case SteadyPart::reliable:
              return value.reliable;
          }
          return value.mean;
        } else {
          return run.*alternative;
        }
      },
      member);
}

const std::vector<ReducedColumn>& reduced_columns() {
  using R = ReducedRun;
  static const std::vector<ReducedColumn> columns = {
      column("id", "1", "run identity (row of /results/runs with this id)", &R::id),
      column("run_row", "1", "row in /results/runs", &R::run_row),
      column("N_x", "1", "columns of the lower half-crystal", &R::cells_x),
      column("N_y", "1", "mobile rows", &R::rows),
      column("alpha", "1", "overlap of nearest neighbours in units of d", &R::alpha),
      column("shear_rate", "1/s", "imposed shear rate", &R::shear_rate),
      column("friction", "1", "particle friction mu_p", &R::friction),
      column("restitution", "1", "nominal restitution e (LAMMPS tsuji)", &R::restitution),
      column("N", "1", "mobile particles", &R::mobile_count),
      column("records", "1", "recorded values in the series", &R::records),
      column("window_records", "1", "final values averaged", &R::window_records),
      column("window_fraction", "1", "the final fraction of the series averaged (reduce --window)",
             &R::window_fraction),
      column("window_start_strain", "1", "strain at the start of the averaging window",
             &R::window_start_strain),
      column("sigma_xx", "Pa", "steady sigma_xx (compressive positive)",
             SteadyPart{&R::sigma_xx, SteadyPart::mean}),
      column("sigma_xx_error", "Pa", "standard error of sigma_xx",
             SteadyPart{&R::sigma_xx, SteadyPart::error}),
      column("sigma_yy", "Pa", "steady sigma_yy, the confining normal stress",
             SteadyPart{&R::sigma_yy, SteadyPart::mean}),
      column("sigma_yy_error", "Pa", "standard error of sigma_yy",
             SteadyPart{&R::sigma_yy, SteadyPart::error}),
      column("sigma_yy_block_size", "1", "block size (records) of the sigma_yy error",
             SteadyPart{&R::sigma_yy, SteadyPart::block_size}),
      column("sigma_xy", "Pa", "steady shear stress sigma_xy",
             SteadyPart{&R::sigma_xy, SteadyPart::mean}),
      column("sigma_xy_error", "Pa", "standard error of sigma_xy",
             SteadyPart{&R::sigma_xy, SteadyPart::error}),
      column("sigma_xy_block_size", "1", "block size (records) of the sigma_xy error",
             SteadyPart{&R::sigma_xy, SteadyPart::block_size}),
      column("mu_b", "1", "bulk friction -sigma_xy/sigma_yy of the steady means",
             SteadyPart{&R::mu_b, SteadyPart::mean}),
      column("mu_b_error", "1", "standard error of mu_b (delta method, block averaged)",
             SteadyPart{&R::mu_b, SteadyPart::error}),
      column("mu_b_block_size", "1", "block size (records) of the mu_b error",
             SteadyPart{&R::mu_b, SteadyPart::block_size}),
      column("mu_b_error_reliable", "1", "1 if the mu_b error met the blocking plateau criterion",
             SteadyPart{&R::mu_b, SteadyPart::reliable}),
      column("coordination_deficit", "1", "steady N(6-Z)",
             SteadyPart{&R::coordination_deficit, SteadyPart::mean}),
      column("coordination_deficit_error", "1", "standard error of N(6-Z)",
             SteadyPart{&R::coordination_deficit, SteadyPart::error}),
      column("coordination_deficit_block_size", "1", "block size (records) of the N(6-Z) error",
             SteadyPart{&R::coordination_deficit, SteadyPart::block_size}),
      column("scaled_deficit", "1", "N(6-Z) alpha^{3/2}", &R::scaled_deficit),
      column("scaled_deficit_error", "1", "standard error of N(6-Z) alpha^{3/2}",
             &R::scaled_deficit_error),
      column("inertial_number", "1", "I = shear_rate d / sqrt(sigma_yy/rho)", &R::inertial_number),
      column("inertial_number_error", "1", "standard error of I", &R::inertial_number_error),
      column("v_d", "m/s", "Orowan dislocation speed L H shear_rate / b", &R::dislocation_speed),
      column("v_s", "m/s", "sound speed scale sqrt(E sqrt(alpha)/rho)", &R::sound_speed),
      column("v_d_over_v_s", "1", "v_d / v_s", &R::velocity_ratio),
      column("kappa", "1", "Tsuji damping coefficient kappa(e)", &R::kappa),
      column("single_dislocation", "1", "1 if N(6-Z) alpha^{3/2} <= the regime threshold",
             &R::single_dislocation),
      column("errors_reliable", "1", "1 if every block-averaged error of the run is reliable",
             &R::errors_reliable),
      column("time_step", "s", "the run's time step dt", &R::time_step),
      column("mu_b_wall", "1", "wall-traction stress ratio -<F_x,top>/(L d)/<sigma_yy>",
             &R::mu_b_wall),
      column("mu_b_wall_error", "1", "standard error of mu_b_wall", &R::mu_b_wall_error),
      column("wall_mismatch", "1",
             "N_y/(N_y+1) mu_b_wall + <sigma_yx>/<sigma_yy> (0 in a steady state)",
             &R::wall_mismatch),
      column("wall_mismatch_error", "1", "standard error of wall_mismatch",
             &R::wall_mismatch_error),
      column("stress_asymmetry", "1", "<sigma_xy - sigma_yx>/<sigma_yy> (0 in a steady state)",
             &R::stress_asymmetry),
      column("stress_asymmetry_error", "1", "standard error of stress_asymmetry",
             &R::stress_asymmetry_error),
      column("rotational_energy_fraction", "1", "<E_rot>/<E_kin> of the mobile particles",
             &R::rotational_energy_fraction),
      column("time_step_over_spin_bound", "1", "dt / dt_spin(alpha, e) (0 at mu_p = 0)",
             &R::time_step_over_spin_bound),
      column("numerically_valid", "1", "1 if every validity check passed (docs/reduce.md)",
             &R::numerically_valid),
      column("validity_reason", "1", "the failed checks and by how much (empty when valid)",
             &R::validity_reason),
      column("v_d_measured", "m/s", "glide velocity of the core relative to the upper half",
             &R::v_d_measured),
      column("v_d_measured_error", "m/s", "standard error of v_d_measured", &R::v_d_measured_error),
      column("v_d_measured_over_orowan", "1", "|v_d_measured| / v_d", &R::v_d_measured_over_orowan),
      column("v_d_measured_over_orowan_error", "1", "standard error of the ratio",
             &R::v_d_measured_over_orowan_error),
      column("dislocations", "1", "median number of dislocation-sized defect clusters",
             &R::dislocations),
      column("passes", "1", "passes of the core through the period over the whole run", &R::passes),
      column("measured_single_dislocation", "1",
             "1 if one cluster glides at v_d (ratio within error of 1)",
             &R::measured_single_dislocation),
      column("in_plateau_fit", "1", "1 if the run is in the plateau fit's subset",
             &R::in_plateau_fit),
      column("in_empirical_fit", "1", "1 if the run is in the empirical fit", &R::in_empirical_fit),
      column("empirical_mu_b", "1", "the fitted empirical mu_b at the run's parameters",
             &R::empirical_mu_b),
      column("empirical_rate_term", "1",
             "its rate part c_0 kappa alpha^{1/2} v_d/v_s + c_1 (v_d/v_s)^3",
             &R::empirical_rate_term),
  };
  return columns;
}

}  // namespace orowan::reduce
