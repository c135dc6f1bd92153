#pragma once
// One DEM simulation of the bicrystal: the state and the time step.
//
// Phases: a simulation is started in one wall protocol (frozen, relaxation at mu_p = 0, or
// shear at a rate and mu_p), which evaluates the initial forces without touching the
// tangential history (LAMMPS `setup`), and is then advanced step by step. With mu_p = 0 the
// frictionless law is used: no tangential history, no torques, no spin integration.
// An optional energy balance (energy_balance.hpp) can be switched on; off, it costs nothing.

#include <functional>
#include <optional>

#include "box.hpp"
#include "checkpoint.hpp"
#include "contact_force_split.hpp"
#include "contact_law_kind.hpp"
#include "dislocation_core.hpp"
#include "energy_balance.hpp"
#include "failure.hpp"
#include "health_check.hpp"
#include "hertz_mindlin_tsuji.hpp"
#include "hertz_tsuji.hpp"
#include "kernel_path.hpp"
#include "neighbor_list.hpp"
#include "observables.hpp"
#include "pair_buffers.hpp"
#include "particles.hpp"
#include "phase_timers.hpp"
#include "scene.hpp"
#include "tangential_history.hpp"
#include "top_wall.hpp"
#include "velocity_verlet.hpp"

namespace orowan::kernel {

class Simulation {
 public:
  using Recorder = std::function<void(const Observables&)>;

  // A simulation of the bicrystal of `scene` (validated), at rest, not yet started.
  explicit Simulation(const Scene& scene);
  // A simulation of arbitrary particles in a box (tests): particles.mobile_* set by the caller.
  Simulation(const Scene& scene, Particles particles, const Box& box);

  void start_frozen(double friction = 0.0);
  void start_relaxation();
  void start_shear(const ShearSettings& settings);
  // Uses the frictional law (hertz_mindlin_tsuji) even at mu_p = 0 (to test that the fast path
  // is equivalent).
  void force_general_contact_law(bool general) { force_general_law_ = general; }
  // Switches the Tsuji damping off (eta = 0), for tests of energy conservation: kappa(e) has no
  // root in (0, 1] (kappa(1) = 3e-4).
  void disable_damping(bool disabled) { damping_disabled_ = disabled; }
  // Switches the energy balance on (it starts from the current state, and starts again at every
  // start_* and restore) or off. On, each step pays one extra pass over the pairs and a few
  // over the particles; the trajectory is the same bit for bit.
  void enable_energy_balance(bool enabled);
  bool energy_balance_enabled() const { return energy_meter_.has_value(); }
  // The terms since the balance was (re)started; throws std::logic_error if it is off.
  EnergyBalance energy_balance() const;
  // Times the phases of every step from now on (phase_timers.hpp), or stops; enabling resets
  // the times. Off, it costs nothing measurable.
  void enable_phase_timers(bool enabled) { timers_ = PhaseTimers{.enabled = enabled}; }
  const PhaseTimers& phase_timers() const { return timers_; }
  // The compilation of the hot loops this simulation runs (kernel_path.hpp): the process's
  // active path when it was constructed, or `path` from now on (throws KernelPathError if this
  // build or CPU cannot run it). Both give the same physics, not the same bits.
  KernelPath kernel_path() const { return kernel_path_; }
  void use_kernel_path(KernelPath path);

  // Advances `steps` steps; every step whose phase step count is a multiple of
  // `record_interval` (> 0) is a recording step and is handed to `recorder`. Stops early if
  // the blow-up detector fires (see failure()).
  void advance(long steps, long record_interval = 0, const Recorder& recorder = {});

  const std::optional<Failure>& failure() const { return failure_; }
  const Observables& last_observables() const { return observables_; }
  const Particles& particles() const { return particles_; }
  const Box& box() const { return box_; }
  const Scene& scene() const { return scene_; }
  const NeighborList& neighbor_list() const { return list_; }
  // Aligned with neighbor_list() (the pair loop keeps its own copy in run order).
  const TangentialHistory& tangential_history() const;
  long step() const { return step_; }
  double shear_rate() const { return shear_rate_; }
  double friction() const { return friction_; }
  // The law of the phase: hertz_tsuji at mu_p = 0, else (or forced) hertz_mindlin_tsuji.
  ContactLawKind contact_law() const { return contact_law_; }
  std::size_t neighbor_builds() const { return neighbor_builds_; }
  HealthLimits& health_limits() { return health_limits_; }

  // Touching neighbours of every particle (walls included), e.g. to picture the dislocation.
  std::vector<int> contact_numbers() const;
  // Steps between two samples of the dislocation core outside recording steps: the core,
  // gliding at the Orowan velocity v_d = L v_w / b, moves at most L/4 between samples, so the
  // tracker unwraps it without aliasing up to twice v_d (0 outside shear: records only). L/4
  // rather than less: a sample costs about one step, and at the demo's fastest rate L/8 made
  // the samples 2.2% of a run (bench/core_tracking.cpp), L/4 1.3%.
  long core_sampling_interval() const;
  DislocationFinder& dislocation_finder() { return dislocation_finder_; }

  Checkpoint checkpoint() const;
  void restore(const Checkpoint& checkpoint);

 private:
  // Every checkpointed field, once (checkpoint_fields.hpp); Self is Simulation or const
  // Simulation.
  template <class Self>
  static auto checkpoint_fields(Self& simulation);
  void start(WallProtocol protocol, double friction, double shear_rate);
  void step_once(bool record);
  double kick_and_drift(const HalfKick& kick);
  double move_top_wall();
  bool fails(std::optional<Failure> failure);
  void add_energy_work_before_forces();
  void update_neighbor_list(double max_displacement_squared);
  void rebuild_neighbor_list();
  void forces_and_final_kick(const HalfKick& kick, bool record);
  void measure();
  void compute_forces(bool update_history, bool record, const HalfKick* kick = nullptr);
  ContactConstants contact_constants() const;
  // Sizes the pair loop's buffers for the law of the phase and the outputs asked for.
  void size_pair_loop_buffers(bool record, bool energy);
  void start_energy_balance();
  void finish_observables();
  void sample_core();
  void count_contacts(std::vector<int>& count) const;

  Scene scene_;
  Box box_;
  Particles particles_;
  NeighborList list_;
  NeighborList previous_list_;     // buffers of the list before the last rebuild (friction only)
  TangentialHistory run_history_;  // the tangential history, in list_'s run order
  mutable TangentialHistory history_;    // the same in list_'s order, refreshed on demand
  mutable bool history_current_ = true;  // history_ matches run_history_
  KernelPath kernel_path_ = active_kernel_path();
  const KernelLoops* loops_ = &kernel_loops(kernel_path_);
  PairScratch scratch_;
  TangentialHistory split_history_;  // what the measurement of the force split may change
  PairSums sums_;
  TopWall wall_;
  double inverse_mass_ = 0.0;
  double inverse_inertia_ = 0.0;
  double shear_rate_ = 0.0;
  double friction_ = 0.0;
  double wall_mean_force_ = 0.0;  // relaxation: mean x force on the top wall particles [N]
  ContactLawKind contact_law_ = ContactLawKind::hertz_tsuji;
  bool force_general_law_ = false;
  bool damping_disabled_ = false;
  long step_ = 0;
  std::size_t neighbor_builds_ = 0;
  Observables observables_;
  std::optional<Failure> failure_;
  HealthLimits health_limits_;
  std::optional<EnergyBalanceMeter> energy_meter_;  // set while the energy balance is on
  ContactForceSplit energy_split_;                  // of the last evaluation, while it is on
  DislocationFinder dislocation_finder_;
  CoreTracker core_tracker_;
  CoreSample core_;                   // the latest sample of the core
  std::vector<int> contact_scratch_;  // contact numbers of the latest core sample
  PhaseTimers timers_;
};

}  // namespace orowan::kernel
