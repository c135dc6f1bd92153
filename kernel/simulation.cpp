#include "simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "bicrystal.hpp"
#include "checkpoint_fields.hpp"
#include "contact_laws.hpp"
#include "velocity_verlet.hpp"

namespace orowan::kernel {

Simulation::Simulation(const Scene& scene)
    : Simulation(scene, build_bicrystal(scene.shape, scene.material),
                 bicrystal_geometry(scene.shape, scene.material).box) {
  validate(scene, /*allow_unstable_time_step=*/true);  // the caller decides on the dt bound
  health_limits_.min_coordination = 1.0;
}

Simulation::Simulation(const Scene& scene, Particles particles, const Box& box)
    : scene_(scene), box_(box), particles_(std::move(particles)) {
  inverse_mass_ = 1.0 / particle_mass(scene_.material);
  inverse_inertia_ = 1.0 / moment_of_inertia(scene_.material);
  list_.skin = scene_.skin_fraction * scene_.material.diameter;
  list_.cutoff = scene_.material.diameter + list_.skin;
  health_limits_.min_coordination = 0.0;
  dislocation_finder_.link_distance =
      core_link_distance_over_b * (1.0 - scene_.shape.alpha) * scene_.material.diameter;
}

void Simulation::start_frozen(double friction) {
  start(WallProtocol::frozen, friction, 0.0);
}

void Simulation::start_relaxation() {
  start(WallProtocol::relaxation, 0.0, 0.0);
}

void Simulation::start_shear(const ShearSettings& settings) {
  validate(settings);
  start(WallProtocol::shear, settings.friction, settings.shear_rate);
}

void Simulation::start(WallProtocol protocol, double friction, double shear_rate) {
  failure_.reset();
  step_ = 0;
  friction_ = friction;
  shear_rate_ = shear_rate;
  contact_law_ = friction > 0.0 || force_general_law_ ? ContactLawKind::hertz_mindlin_tsuji
                                                      : ContactLawKind::hertz_tsuji;
  if (!needs_rotation(contact_law_)) {
    std::fill(particles_.omega.begin(), particles_.omega.end(), 0.0);
  }

  // Walls: the bottom row is at rest; the top row's velocity is set by its protocol.
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    if (particles_.is_mobile(i)) continue;
    particles_.vx[i] = particles_.vy[i] = particles_.omega[i] = 0.0;
  }
  wall_ = TopWall{};
  wall_.protocol = protocol;
  if (protocol == WallProtocol::shear) {
    wall_.start_shear(particles_, shear_rate * box_.height);
    for (std::size_t i = particles_.mobile_end; i < particles_.size(); ++i) {
      particles_.vx[i] = wall_.velocity;
    }
  }

  run_history_ = TangentialHistory{};
  history_ = TangentialHistory{};
  history_current_ = true;
  rebuild_neighbor_list();
  // Zero: no contact has history yet.
  if (needs_history(contact_law_)) run_history_.resize_for(list_);
  history_current_ = false;
  core_tracker_ = CoreTracker{};
  compute_forces(/*update_history=*/false, /*record=*/true);
  finish_observables();
  if (energy_meter_) start_energy_balance();
}

void Simulation::advance(long steps, long record_interval, const Recorder& recorder) {
  for (long s = 0; s < steps && !failure_; ++s) {
    const bool record = record_interval > 0 && (step_ + 1) % record_interval == 0;
    step_once(record);
    // Outside recording steps only the core is sampled, on its own schedule (step count only,
    // so a resumed run samples the same steps).
    const long interval = core_sampling_interval();
    if (!record && !failure_ && interval > 0 && step_ % interval == 0) {
      timers_.time(StepPhase::measure, [&] { sample_core(); });
    }
    if (record && !failure_ && recorder) recorder(observables_);
  }
}

// One velocity-Verlet step (LAMMPS fix nve/sphere order), one timed line per phase:
//   - half kick and drift of the mobile particles (and half kick of the spins with friction);
//   - the top wall follows its protocol; a non-finite position stops the run;
//   - (energy balance on: the work of the last forces over the first half step);
//   - rebuild the neighbour list if anything moved more than half the skin;
//   - forces (plus virial and contact count on recording steps), the final half kick;
//   - on recording steps: the observables, then the health check (health_check.hpp).
void Simulation::step_once(bool record) {
  const HalfKick kick = half_kick_of(particles_, scene_.time_step, inverse_mass_, inverse_inertia_,
                                     needs_rotation(contact_law_));
  double moved = timers_.time(StepPhase::kick_and_drift, [&] { return kick_and_drift(kick); });
  ++step_;
  moved = std::max(moved, timers_.time(StepPhase::wall, [&] { return move_top_wall(); }));
  if (fails(check_positions(step_, moved))) return;
  if (energy_meter_) {
    timers_.time(StepPhase::energy_balance, [&] { add_energy_work_before_forces(); });
  }
  timers_.time(StepPhase::neighbours, [&] { update_neighbor_list(moved); });
  if (failure_) return;
  timers_.time(StepPhase::forces, [&] { forces_and_final_kick(kick, record); });
  if (record) timers_.time(StepPhase::measure, [&] { measure(); });
}

// Returns the largest squared displacement since the neighbour list was built [m^2].
double Simulation::kick_and_drift(const HalfKick& kick) {
  return loops_->half_kick_and_drift(particles_, kick, scene_.time_step, list_);
}

void Simulation::use_kernel_path(KernelPath path) {
  loops_ = &kernel_loops(path);
  kernel_path_ = path;
}

// Keeps `failure` (if any) as the run's failure; true if there is one.
bool Simulation::fails(std::optional<Failure> failure) {
  if (failure) failure_ = std::move(failure);
  return failure_.has_value();
}

// The energy balance's work of the last forces over the first half step.
void Simulation::add_energy_work_before_forces() {
  energy_meter_->add_work_before_forces(energy_split_, particles_);
}

void Simulation::update_neighbor_list(double max_displacement_squared) {
  const double half_skin = 0.5 * list_.skin;
  if (max_displacement_squared > half_skin * half_skin) rebuild_neighbor_list();
}

// The forces at the new positions, then velocity Verlet's final half kick: fused into the pair
// loop (pass 2 of pair_loop.hpp), unless the energy balance must first read the half-step
// velocities. In relaxation the top wall then gets its own half kick from its mean force.
void Simulation::forces_and_final_kick(const HalfKick& kick, bool record) {
  if (energy_meter_) {
    compute_forces(/*update_history=*/true, record);
    timers_.time(StepPhase::energy_balance,
                 [&] { energy_meter_->add_work_after_forces(energy_split_, particles_); });
    apply_half_kick(particles_, kick);
  } else {
    compute_forces(/*update_history=*/true, record, &kick);
  }
  if (wall_.protocol == WallProtocol::relaxation) {
    wall_.velocity += 0.5 * scene_.time_step * inverse_mass_ * wall_mean_force_;
    for (std::size_t i = particles_.mobile_end; i < particles_.size(); ++i) {
      particles_.vx[i] = wall_.velocity;
    }
  }
}

// The observables of a recording step and the health check on them.
void Simulation::measure() {
  finish_observables();
  fails(check_observables(observables_, health_limits_, scene_.material.diameter));
}

// Moves the top wall row by its protocol; returns its largest squared displacement since the
// neighbour list was built.
double Simulation::move_top_wall() {
  const double dt = scene_.time_step;
  double* const x = particles_.x.data();
  double* const vx = particles_.vx.data();
  const std::size_t begin = particles_.mobile_end, end = particles_.size();
  switch (wall_.protocol) {
    case WallProtocol::frozen:
      return 0.0;
    case WallProtocol::relaxation:
      wall_.velocity += 0.5 * dt * inverse_mass_ * wall_mean_force_;
      wall_.displacement += dt * wall_.velocity;
      for (std::size_t i = begin; i < end; ++i) {
        vx[i] = wall_.velocity;
        x[i] += dt * vx[i];
      }
      break;
    case WallProtocol::shear:
      wall_.displacement = wall_.shear_displacement(step_, dt);
      for (std::size_t i = begin; i < end; ++i) {
        x[i] = wall_.start_x[i - begin] + wall_.displacement - wall_.image_shift[i - begin];
      }
      break;
  }
  double max_displacement_squared = 0.0;
  for (std::size_t i = begin; i < end; ++i) {
    const double dx = x[i] - list_.x_at_build[i];
    max_displacement_squared = std::max(max_displacement_squared, dx * dx);
  }
  return max_displacement_squared;
}

void Simulation::rebuild_neighbor_list() {
  const double length = box_.length;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const double shift = length * std::floor(particles_.x[i] / length);
    if (shift == 0.0) continue;
    particles_.x[i] -= shift;
    if (wall_.protocol == WallProtocol::shear && i >= particles_.mobile_end) {
      wall_.image_shift[i - particles_.mobile_end] += shift;
    }
  }
  if (fails(check_escape(step_, particles_, box_.height, scene_.material.diameter))) return;
  if (needs_history(contact_law_)) {
    // The list the history is aligned with becomes previous_list_; the new list is built in the
    // buffers of the one before (no allocation, no copy). The history is carried over in list
    // order (pairs new to the list start at zero) and returned to run order.
    std::swap(list_, previous_list_);
    list_.cutoff = previous_list_.cutoff;
    list_.skin = previous_list_.skin;
    list_.build(particles_, box_);
    if (run_history_.x.size() == previous_list_.size()) {
      history_.from_run_order(previous_list_, run_history_);
      history_.carry_over(previous_list_, list_);
    } else {
      history_.resize_for(list_);  // the first list of a phase: no history yet
    }
    history_.to_run_order(list_, run_history_);
    history_current_ = true;
  } else {
    list_.build(particles_, box_);
  }
  ++neighbor_builds_;
}

ContactConstants Simulation::contact_constants() const {
  ContactConstants constants =
      make_contact_constants(scene_.material, scene_.restitution, friction_, scene_.time_step);
  if (damping_disabled_) constants.damping_prefactor = 0.0;
  constants.tangential_damping = scene_.tangential_damping;
  return constants;
}

void Simulation::size_pair_loop_buffers(bool record, bool energy) {
  const PairLoopShape shape = with_contact_law(contact_law_, {}, [&]<class Law>(const Law&) {
    return pair_loop_shape<Law>(record, energy);
  });
  size_pair_buffers(shape, list_, particles_.size(), scratch_, energy ? &energy_split_ : nullptr);
}

void Simulation::compute_forces(bool update_history, bool record, const HalfKick* kick) {
  const PairLoopOutputs outputs{.sums = record ? &sums_ : nullptr,
                                .kick = kick,
                                .split = energy_meter_ ? &energy_split_ : nullptr};
  size_pair_loop_buffers(record, energy_meter_.has_value());
  loops_->pair_forces(contact_constants(), contact_law_, list_, particles_, run_history_,
                      update_history, scratch_, outputs);
  if (needs_history(contact_law_)) history_current_ = false;
  if (wall_.protocol == WallProtocol::relaxation) wall_mean_force_ = wall_.mean_force_x(particles_);
}

void Simulation::enable_energy_balance(bool enabled) {
  if (!enabled) {
    energy_meter_.reset();
    return;
  }
  energy_meter_.emplace();
  start_energy_balance();
}

// Starts the balance from the current state. The meter needs the velocities the last forces
// were evaluated with: the current ones right after a start (no kick), else the half-step ones,
// recovered by undoing the final half kick on a copy (and, in relaxation, the wall's).
void Simulation::start_energy_balance() {
  const double kinetic =
      mobile_kinetic_energy(particles_, 1.0 / inverse_mass_, 1.0 / inverse_inertia_);
  const auto measure = [&](const Particles& evaluated) {
    size_pair_loop_buffers(/*record=*/false, /*energy=*/true);
    split_history_ = run_history_;
    loops_->contact_force_split(contact_constants(), contact_law_, list_, evaluated, run_history_,
                                split_history_, scratch_, energy_split_);
    energy_meter_->start(scene_.time_step, energy_split_, kinetic);
  };
  if (step_ == 0) {
    measure(particles_);
    return;
  }
  Particles evaluated = particles_;
  const HalfKick kick = half_kick_of(evaluated, scene_.time_step, inverse_mass_, inverse_inertia_,
                                     needs_rotation(contact_law_));
  apply_half_kick(evaluated, kick, /*direction=*/-1.0);
  if (wall_.protocol == WallProtocol::relaxation) {
    const double wall_velocity =
        wall_.velocity - 0.5 * scene_.time_step * inverse_mass_ * wall_mean_force_;
    for (std::size_t i = evaluated.mobile_end; i < evaluated.size(); ++i) {
      evaluated.vx[i] = wall_velocity;
    }
  }
  measure(evaluated);
}

EnergyBalance Simulation::energy_balance() const {
  if (!energy_meter_) {
    throw std::logic_error("energy balance is off: call enable_energy_balance(true) first");
  }
  return energy_meter_->balance(
      mobile_kinetic_energy(particles_, 1.0 / inverse_mass_, 1.0 / inverse_inertia_));
}

const TangentialHistory& Simulation::tangential_history() const {
  if (!history_current_) {
    history_.from_run_order(list_, run_history_);
    history_current_ = true;
  }
  return history_;
}

void Simulation::finish_observables() {
  const double mass = 1.0 / inverse_mass_;
  const double inertia = 1.0 / inverse_inertia_;
  sample_core();
  double mvxx = 0.0, mvyy = 0.0, mvxy = 0.0, spin2 = 0.0;
  for (std::size_t i = particles_.mobile_begin; i < particles_.mobile_end; ++i) {
    mvxx += particles_.vx[i] * particles_.vx[i];
    mvyy += particles_.vy[i] * particles_.vy[i];
    mvxy += particles_.vx[i] * particles_.vy[i];
    spin2 += particles_.omega[i] * particles_.omega[i];
  }
  mvxx *= mass;
  mvyy *= mass;
  mvxy *= mass;
  double wall_fx = 0.0, wall_fy = 0.0;
  for (std::size_t i = particles_.mobile_end; i < particles_.size(); ++i) {
    wall_fx += particles_.fx[i];
    wall_fy += particles_.fy[i];
  }
  const double volume = box_.volume();
  const double mobile = static_cast<double>(particles_.mobile_count());
  Observables& o = observables_;
  o.step = step_;
  o.time = static_cast<double>(step_) * scene_.time_step;
  o.strain = wall_.protocol == WallProtocol::shear ? shear_rate_ * o.time : 0.0;
  o.sigma_xx = (mvxx + sums_.virial_xx) / volume;
  o.sigma_yy = (mvyy + sums_.virial_yy) / volume;
  o.sigma_xy = (mvxy + sums_.virial_xy) / volume;
  o.sigma_yx = (mvxy + sums_.virial_yx) / volume;
  o.coordination = mobile > 0.0 ? sums_.mobile_contacts / mobile : 0.0;
  o.coordination_deficit = 6.0 * mobile - sums_.mobile_contacts;
  o.rotational_kinetic_energy = 0.5 * inertia * spin2;
  o.kinetic_energy = 0.5 * (mvxx + mvyy) + o.rotational_kinetic_energy;
  o.elastic_energy = sums_.elastic_energy;
  o.wall_force_x = wall_fx;
  o.wall_force_y = wall_fy;
  o.wall_displacement = wall_.displacement;
  o.max_overlap = sums_.max_overlap;
  o.dislocation_count = core_.dislocation_count;
  o.core_size = core_.core_size;
  o.core_x = core_.core_size > 0 ? core_tracker_.unwrapped_x : std::nan("");
  o.core_y = core_.core_size > 0 ? core_.core_y : std::nan("");
}

long Simulation::core_sampling_interval() const {
  if (wall_.protocol != WallProtocol::shear || shear_rate_ <= 0.0) return 0;
  // L/4 at v_d = L shear_rate H / b takes b / (4 shear_rate H).
  const double b = (1.0 - scene_.shape.alpha) * scene_.material.diameter;
  const double steps = b / (4.0 * shear_rate_ * box_.height * scene_.time_step);
  return std::max(1L, static_cast<long>(std::floor(steps)));
}

void Simulation::sample_core() {
  count_contacts(contact_scratch_);
  core_ = dislocation_finder_.find(particles_, box_, list_, contact_scratch_);
  if (core_.core_size > 0) core_tracker_.follow(core_.core_x, box_.length);
}

std::vector<int> Simulation::contact_numbers() const {
  std::vector<int> count;
  count_contacts(count);
  return count;
}

void Simulation::count_contacts(std::vector<int>& count) const {
  count.assign(particles_.size(), 0);
  const double d2 = scene_.material.diameter * scene_.material.diameter;
  for (std::size_t p = 0; p < list_.size(); ++p) {
    const std::int32_t i = list_.first[p], j = list_.second[p];
    const double dx = particles_.x[i] - particles_.x[j] - list_.shift_x[p];
    const double dy = particles_.y[i] - particles_.y[j];
    if (dx * dx + dy * dy < d2) {
      ++count[i];
      ++count[j];
    }
  }
}

// The table of checkpoint() and restore(). The history is its list-order copy: checkpoint()
// refreshes it first, restore() returns it to run order after; the runs of the list are
// recomputed from its pair arrays.
template <class Self>
auto Simulation::checkpoint_fields(Self& s) {
  auto& p = s.particles_;
  auto& list = s.list_;
  auto& wall = s.wall_;
  auto& core = s.core_tracker_;
  const auto field = [](const char* name, auto& value, Format1Place format1 = {}) {
    return checkpoint_field(name, value, format1);
  };
  return std::tuple{field("x", p.x),
                    field("y", p.y),
                    field("vx", p.vx),
                    field("vy", p.vy),
                    field("omega", p.omega),
                    field("fx", p.fx),
                    field("fy", p.fy),
                    field("torque", p.torque),
                    field("mobile_begin", p.mobile_begin, {"state", 4}),
                    field("mobile_end", p.mobile_end, {"state", 5}),
                    field("list_first", list.first),
                    field("list_second", list.second),
                    field("list_group_begin", list.group_begin),
                    field("list_shift_x", list.shift_x),
                    field("list_virial_weight", list.virial_weight),
                    field("list_x_at_build", list.x_at_build),
                    field("list_y_at_build", list.y_at_build),
                    field("history_x", s.history_.x),
                    field("history_y", s.history_.y),
                    field("wall_protocol", wall.protocol, {"state", 1}),
                    field("wall_start_x", wall.start_x),
                    field("wall_image_shift", wall.image_shift),
                    field("wall_velocity", wall.velocity, {"scalars", 0}),
                    field("wall_displacement", wall.displacement, {"scalars", 1}),
                    field("wall_mean_force", s.wall_mean_force_, {"scalars", 2}),
                    field("shear_rate", s.shear_rate_, {"scalars", 3}),
                    field("friction", s.friction_, {"scalars", 4}),
                    field("contact_law", s.contact_law_, {"state", 2}),
                    field("step", s.step_, {"state", 0}),
                    field("neighbor_builds", s.neighbor_builds_, {"state", 3}),
                    field("core_has_previous", core.has_previous, {"core_tracker", 0}),
                    field("core_previous_wrapped_x", core.previous_wrapped_x, {"core_tracker", 1}),
                    field("core_unwrapped_x", core.unwrapped_x, {"core_tracker", 2})};
}

Checkpoint Simulation::checkpoint() const {
  tangential_history();  // the list-order copy the table holds, current
  return write_checkpoint_fields(checkpoint_fields(*this));
}

void Simulation::restore(const Checkpoint& c) {
  read_checkpoint_fields(c, checkpoint_fields(*this));
  list_.index_runs();
  history_.to_run_order(list_, run_history_);
  history_current_ = true;
  failure_.reset();
  if (energy_meter_) start_energy_balance();
}

}  // namespace orowan::kernel
