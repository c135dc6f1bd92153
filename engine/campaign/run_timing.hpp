#pragma once
// The time step and step counts of one run under the campaign's time-step policy.
//
// fixed:  dt = time_step.max and the protocol as written (the study's protocol).
// stable: the run's target is dt* = min(max, safety dt_bound(alpha), and for mu_p > 0
//         safety dt_spin(alpha, e)) (kernel/stability.hpp). A run whose target is below max
//         takes the largest dt <= dt* for which its record interval is a whole number of steps
//         covering the same simulated time as the protocol's:
//             record_interval' = ceil(record_interval max / dt*),
//             dt = max record_interval / record_interval',
//         and every other step count is scaled by f = record_interval' / record_interval
//         (relaxation, shear and checkpoint steps rounded to the nearest step, the adaptive
//         check interval and the snapshot interval kept whole numbers of record intervals). So
//         the run records and takes its snapshots at the same simulated times, hence at the same
//         strains, as a run at max, and covers the same relaxation and shear time to within one
//         step. Scaling the counts (rather than
//         writing the protocol in seconds) keeps every existing campaign file and run identity
//         as it was.
// A relaxation serves the shear runs of its (size, alpha, e) that share its time step: with the
// stable policy a scene whose frictional runs need a smaller dt gets a second relaxation at it.

#include "engine/campaign/campaign.hpp"
#include "kernel/scene.hpp"

namespace orowan::engine {

struct RunTiming {
  double time_step = 0.0;  // [s]
  Protocol protocol;       // the campaign's protocol in this run's steps
};

// `scene` gives the material, alpha and e (its time_step is ignored); `friction` the mu_p of
// the shear run (0 for a relaxation run on its own).
RunTiming run_timing(const Campaign& campaign, const kernel::Scene& scene, double friction);

// The policy's target dt* for a run before rounding to whole record intervals [s].
double target_time_step(const Campaign& campaign, const kernel::Scene& scene, double friction);

}  // namespace orowan::engine
