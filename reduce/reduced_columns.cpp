#include "reduced_columns.hpp"

namespace orowan::reduce {

const std::vector<ReducedColumn>& reduced_columns() {
  using R = ReducedRun;
  static const std::vector<ReducedColumn> columns = {
      {"id", "", "run identity (row of /results/runs with this id)", &R::id},
      {"run_row", "", "row in /results/runs", &R::run_row},
      {"N_x", "", "columns of the lower half-crystal", &R::cells_x},
      {"N_y", "", "mobile rows", &R::rows},
      {"alpha", "", "overlap of nearest neighbours in units of d", &R::alpha},
      {"shear_rate", "1/s", "imposed shear rate", &R::shear_rate},
      {"friction", "", "particle friction mu_p", &R::friction},
      {"restitution", "", "nominal restitution e (LAMMPS tsuji)", &R::restitution},
      {"N", "", "mobile particles", &R::mobile_count},
      {"records", "", "recorded values in the series", &R::records},
      {"window_records", "", "final values averaged", &R::window_records},
      {"window_start_strain", "", "strain at the start of the averaging window",
       &R::window_start_strain},
      {"sigma_xx", "Pa", "steady sigma_xx (compressive positive)", &R::sigma_xx},
      {"sigma_xx_error", "Pa", "standard error of sigma_xx", &R::sigma_xx_error},
      {"sigma_yy", "Pa", "steady sigma_yy, the confining normal stress", &R::sigma_yy},
      {"sigma_yy_error", "Pa", "standard error of sigma_yy", &R::sigma_yy_error},
      {"sigma_yy_block_size", "", "block size (records) of the sigma_yy error",
       &R::sigma_yy_block_size},
      {"sigma_xy", "Pa", "steady shear stress sigma_xy", &R::sigma_xy},
      {"sigma_xy_error", "Pa", "standard error of sigma_xy", &R::sigma_xy_error},
      {"sigma_xy_block_size", "", "block size (records) of the sigma_xy error",
       &R::sigma_xy_block_size},
      {"mu_b", "", "bulk friction -sigma_xy/sigma_yy of the steady means", &R::mu_b},
      {"mu_b_error", "", "standard error of mu_b (delta method, block averaged)", &R::mu_b_error},
      {"mu_b_block_size", "", "block size (records) of the mu_b error", &R::mu_b_block_size},
      {"mu_b_error_reliable", "", "1 if the mu_b error met the blocking plateau criterion",
       &R::mu_b_error_reliable},
      {"coordination_deficit", "", "steady N(6-Z)", &R::coordination_deficit},
      {"coordination_deficit_error", "", "standard error of N(6-Z)",
       &R::coordination_deficit_error},
      {"coordination_deficit_block_size", "", "block size (records) of the N(6-Z) error",
       &R::coordination_deficit_block_size},
      {"scaled_deficit", "", "N(6-Z) alpha^{3/2}", &R::scaled_deficit},
      {"scaled_deficit_error", "", "standard error of N(6-Z) alpha^{3/2}",
       &R::scaled_deficit_error},
      {"inertial_number", "", "I = shear_rate d / sqrt(sigma_yy/rho)", &R::inertial_number},
      {"inertial_number_error", "", "standard error of I", &R::inertial_number_error},
      {"v_d", "m/s", "Orowan dislocation speed L H shear_rate / b", &R::dislocation_speed},
      {"v_s", "m/s", "sound speed scale sqrt(E sqrt(alpha)/rho)", &R::sound_speed},
      {"v_d_over_v_s", "", "v_d / v_s", &R::velocity_ratio},
      {"kappa", "", "Tsuji damping coefficient kappa(e)", &R::kappa},
      {"single_dislocation", "", "1 if N(6-Z) alpha^{3/2} <= the regime threshold",
       &R::single_dislocation},
      {"errors_reliable", "", "1 if every block-averaged error of the run is reliable",
       &R::errors_reliable},
      {"in_plateau_fit", "", "1 if the run is in the plateau fit's subset", &R::in_plateau_fit},
      {"in_empirical_fit", "", "1 if the run is in the empirical fit", &R::in_empirical_fit},
      {"empirical_mu_b", "", "the fitted empirical mu_b at the run's parameters",
       &R::empirical_mu_b},
      {"empirical_rate_term", "", "its rate part c_0 kappa alpha^{1/2} v_d/v_s + c_1 (v_d/v_s)^3",
       &R::empirical_rate_term},
  };
  return columns;
}

}  // namespace orowan::reduce
