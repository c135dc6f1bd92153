#pragma once
// Low-velocity plateau of the bulk friction: mu_b = mu_0 + c mu_p.
//
// At the lowest shear rates the dislocation glides slowly enough that mu_b no longer depends
// on the rate (a Peierls-like plateau); what remains is a floor mu_0 and the share of the
// particle friction mu_p that the core transmits, c. The study reports mu_0 = 8.4e-4, c = 2.8
// at (400,40), e = 0.4.
//
// Subset (default): the runs in the single-dislocation regime at the lowest shear rate found
// among them, optionally restricted to one size and/or one restitution. Weighted by
// 1/mu_b_error^2 when every error in the subset is a reliable block-averaged error, unweighted
// otherwise; parameter errors from linear_least_squares.hpp (scaled by the residual variance).

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "reduce/reduced_run.hpp"

namespace orowan::reduce {

// The study's plateau fit at (400,40), e = 0.4, printed beside ours.
inline constexpr double study_plateau_mu_0 = 8.4e-4;
inline constexpr double study_plateau_slope = 2.8;

struct PlateauSelection {
  std::optional<int> cells_x, rows;   // restrict to one size (N_x, N_y)
  std::optional<double> restitution;  // restrict to one nominal e
};

struct PlateauFit {
  bool determined = false;  // false: too few runs or mu_p values; `reason` says which
  std::string reason;
  std::string subset;       // human-readable description of the runs used
  double shear_rate = 0.0;  // the rate of the runs used [1/s]
  std::size_t run_count = 0;
  bool weighted = false;
  double mu_0 = 0.0, mu_0_error = 0.0;
  double slope = 0.0, slope_error = 0.0;  // c
  double residual_rms = 0.0;              // of mu_b
};

// Indices of `runs` in the plateau subset (single-dislocation, lowest rate, selection).
std::vector<std::size_t> plateau_subset(std::span<const ReducedRun> runs,
                                        const PlateauSelection& selection);

PlateauFit fit_plateau(std::span<const ReducedRun> runs, const PlateauSelection& selection);

}  // namespace orowan::reduce
