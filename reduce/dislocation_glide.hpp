#pragma once
// The dislocation's glide measured from its recorded core position, against Orowan's relation.
//
// Kinematics (docs/reduce.md): the lower half-crystal holds N_x columns of spacing b, the upper
// one N_x + 1 of spacing b' = L / (N_x + 1), and the core sits where the two rows at the glide
// plane are out of register by half a spacing. With the lower half at rest and the upper half
// moving at the wall speed v_w = shear_rate H (a steady elastic strain: every layer of each half
// at its mean velocity), that point moves at
//     dX/dt = v_w b / (b - b') = (N_x + 1) v_w   in the lab frame,
// i.e. at N_x v_w = L H shear_rate / b = v_d relative to the upper half. So
//     v_d_measured = dX/dt - v_w
// equals the Orowan velocity v_d exactly when one dislocation carries all of the slip; where
// the crystal breaks down (more defect clusters, slip elsewhere) the ratio departs from 1.
//
// dX/dt is the least-squares slope of the unwrapped core x against time over the steady window;
// its error is the block-averaged standard error of the velocity between consecutive records
// (block_average.hpp), which carries the hops of a core that glides by jumps at slow rates.

#include <cstddef>

#include "reduce/shear_run.hpp"

namespace orowan::reduce {

struct RegimeThresholds {
  // Measured single-dislocation regime: a median of one cluster and a velocity ratio within
  // max(error_multiple errors, ratio_tolerance) of 1 (docs/reduce.md).
  double error_multiple = 3.0;
  double ratio_tolerance = 0.03;
};

struct DislocationGlide {
  double v_d_measured = 0.0, v_d_measured_error = 0.0;  // [m/s]
  double v_d_measured_over_orowan = 0.0, v_d_measured_over_orowan_error = 0.0;
  double dislocations = 0.0;  // median count of dislocation-sized clusters over the window
  double passes = 0.0;        // glide relative to the upper half over the whole series / L
  bool measured_single_dislocation = false;
};

DislocationGlide measure_glide(const ShearRun& run, const RecordedSeries& series, std::size_t begin,
                               const RegimeThresholds& thresholds = {});

}  // namespace orowan::reduce
