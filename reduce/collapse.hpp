#pragma once
// How well a rate variable x organises the friction: the scatter of log mu_b about a smooth
// master curve in log x, normalised by the spread of log mu_b itself.
//
// Runs are compared within groups that x is not meant to explain (the reducer groups by mu_p
// and e, so that alpha and the system size vary inside a group). In each group g a master
// curve, a least-squares polynomial of degree min(degree, distinct x - 1) in u = log x, is
// fitted to y = log mu_b. Pooled over the groups, with r the residuals and p_g the curve's
// parameter count:
//   Q = sqrt( sum_g sum_i r_gi^2 / sum_g (n_g - p_g) ) / sqrt( sum_g sum_i (y_gi - <y>_g)^2 / sum_g
//   (n_g - 1) ),
// the residual standard deviation over the standard deviation of y inside the groups, i.e.
// sqrt(1 - adjusted R^2). Q = 0: every run on its group's curve of x (perfect collapse);
// Q ~ 1: x explains none of the variation; the smaller Q, the better x organises mu_b.
// Computed on the same runs for every x, so the Q of v_d/v_s and of I compare directly.
// A group with no more runs than curve parameters, or fewer than 2 distinct x, is skipped.

#include <span>
#include <string>

namespace orowan::reduce {

struct CollapseQuality {
  bool determined = false;
  std::string reason;                        // why not, when not determined
  std::size_t run_count = 0;                 // runs in the groups used
  std::size_t group_count = 0;               // groups used
  std::size_t skipped_runs = 0;              // runs of the groups skipped
  double quality = 0.0;                      // Q above
  double residual_standard_deviation = 0.0;  // of log mu_b about the master curves
};

// x and mu_b positive and finite, `group` one label per run (any integers); throws
// std::invalid_argument otherwise or if the sizes differ.
CollapseQuality collapse_quality(std::span<const double> x, std::span<const double> mu_b,
                                 std::span<const long> group, int degree = 3);

}  // namespace orowan::reduce
