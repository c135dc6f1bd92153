// Checkpoint and restore continue a run bit for bit (reference: the uninterrupted run itself).
// A small relaxed bicrystal (small_relaxed_crystal.hpp) is sheared with friction mu_p = 0.1,
// so that the tangential history, the spins and the neighbour list all carry state: run A
// steps, checkpoint, run B more; restore the checkpoint into a fresh Simulation and run the
// same B steps. Every position, velocity, spin, history entry and recorded observable must be
// equal (EXPECT_EQ on doubles: the same operations on the same numbers). A is chosen off a
// neighbour-rebuild step and B crosses several rebuilds (history carry-over). The relaxation
// phase (top wall driven by its mean force) is checked the same way. A checkpoint of format 1
// (the scalars in positional arrays, kernel/checkpoint_format.hpp) restores to the same
// continuation, and so does one of format 2 (the law as the integer "frictional" instead of its
// name), with either law; a format newer than the build, or an unknown law, is refused.

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "kernel/checkpoint_format.hpp"
#include "kernel/simulation.hpp"
#include "small_relaxed_crystal.hpp"

namespace orowan::kernel::test {
namespace {

void expect_same_state(const Simulation& a, const Simulation& b) {
  const Particles& p = a.particles();
  const Particles& q = b.particles();
  ASSERT_EQ(p.size(), q.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p.x[i], q.x[i]) << "particle " << i;
    EXPECT_EQ(p.y[i], q.y[i]) << "particle " << i;
    EXPECT_EQ(p.vx[i], q.vx[i]) << "particle " << i;
    EXPECT_EQ(p.vy[i], q.vy[i]) << "particle " << i;
    EXPECT_EQ(p.omega[i], q.omega[i]) << "particle " << i;
  }
  EXPECT_EQ(a.tangential_history().x, b.tangential_history().x);
  EXPECT_EQ(a.tangential_history().y, b.tangential_history().y);
  EXPECT_EQ(a.step(), b.step());
  EXPECT_EQ(a.neighbor_builds(), b.neighbor_builds());
}

// Runs `steps` steps recording every 50th; returns the records.
std::vector<Observables> run(Simulation& simulation, long steps) {
  std::vector<Observables> records;
  simulation.advance(steps, 50, [&](const Observables& o) { records.push_back(o); });
  return records;
}

void expect_same_records(const std::vector<Observables>& a, const std::vector<Observables>& b) {
  ASSERT_EQ(a.size(), b.size());
  ASSERT_FALSE(a.empty());
  for (std::size_t r = 0; r < a.size(); ++r) {
    EXPECT_EQ(a[r].step, b[r].step);
    EXPECT_EQ(a[r].sigma_xx, b[r].sigma_xx) << "record " << r;
    EXPECT_EQ(a[r].sigma_yy, b[r].sigma_yy) << "record " << r;
    EXPECT_EQ(a[r].sigma_xy, b[r].sigma_xy) << "record " << r;
    EXPECT_EQ(a[r].sigma_yx, b[r].sigma_yx) << "record " << r;
    EXPECT_EQ(a[r].coordination_deficit, b[r].coordination_deficit);
    EXPECT_EQ(a[r].kinetic_energy, b[r].kinetic_energy);
    EXPECT_EQ(a[r].wall_displacement, b[r].wall_displacement);
  }
}

TEST(CheckpointRestore, FrictionalShearContinuesBitForBit) {
  Simulation original = small_relaxed_crystal();
  // Shear rate 5: the top wall crosses half the skin every ~450 steps (H = 7.4 d).
  original.start_shear({/*shear_rate=*/5.0, /*friction=*/0.1});
  original.advance(1236);  // A = 1237 steps, the last of which does not rebuild the list
  const std::size_t builds_before_last_step = original.neighbor_builds();
  original.advance(1);
  EXPECT_EQ(original.neighbor_builds(), builds_before_last_step);
  const Checkpoint checkpoint = original.checkpoint();
  const std::size_t builds_at_checkpoint = original.neighbor_builds();

  // The history is really in play: some contacts carry a tangential displacement.
  std::size_t loaded_contacts = 0;
  for (std::size_t p = 0; p < original.tangential_history().x.size(); ++p) {
    if (original.tangential_history().x[p] != 0.0) ++loaded_contacts;
  }
  EXPECT_GT(loaded_contacts, 100u);

  const std::vector<Observables> continued = run(original, 2000);  // B
  EXPECT_GE(original.neighbor_builds(), builds_at_checkpoint + 3);

  Simulation restored(small_crystal_scene());
  restored.restore(checkpoint);
  const std::vector<Observables> resumed = run(restored, 2000);
  expect_same_state(original, restored);
  expect_same_records(continued, resumed);
}

// The same state in format 2: the law as the integer flag "frictional" instead of its name.
Checkpoint as_format_2(Checkpoint c) {
  const std::string law = c.texts.at("contact_law");
  EXPECT_TRUE(law == "hertz_tsuji" || law == "hertz_mindlin_tsuji") << law;
  c.texts.erase("contact_law");
  c.integers["frictional"] = {law == "hertz_mindlin_tsuji" ? 1 : 0};
  c.integers["format"] = {2};
  return c;
}

// The same state in format 1: the named scalars of format 2 gathered into the positional arrays.
Checkpoint as_format_1(Checkpoint c) {
  c = as_format_2(std::move(c));
  const auto take_real = [&](const char* name) {
    const double value = c.reals.at(name).at(0);
    c.reals.erase(name);
    return value;
  };
  const auto take_integer = [&](const char* name) {
    const std::int64_t value = c.integers.at(name).at(0);
    c.integers.erase(name);
    return value;
  };
  c.integers.erase("format");
  c.reals["scalars"] = {take_real("wall_velocity"), take_real("wall_displacement"),
                        take_real("wall_mean_force"), take_real("shear_rate"),
                        take_real("friction")};
  const double has_previous = take_integer("core_has_previous") != 0 ? 1.0 : 0.0;
  c.reals["core_tracker"] = {has_previous, take_real("core_previous_wrapped_x"),
                             take_real("core_unwrapped_x")};
  c.integers["state"] = {take_integer("step"),         take_integer("wall_protocol"),
                         take_integer("frictional"),   take_integer("neighbor_builds"),
                         take_integer("mobile_begin"), take_integer("mobile_end")};
  return c;
}

// A checkpoint of `original` converted by `convert` restores to the same continuation, with the
// same law.
void expect_converted_checkpoint_continues(Simulation& original,
                                           Checkpoint (*convert)(Checkpoint)) {
  const Checkpoint checkpoint = original.checkpoint();
  EXPECT_EQ(checkpoint.integers.at("format"), std::vector<std::int64_t>{checkpoint_format});
  const std::vector<Observables> continued = run(original, 1000);

  Simulation restored(small_crystal_scene());
  restored.restore(convert(checkpoint));
  EXPECT_EQ(restored.contact_law(), original.contact_law());
  const std::vector<Observables> resumed = run(restored, 1000);
  expect_same_state(original, restored);
  expect_same_records(continued, resumed);
}

TEST(CheckpointRestore, CheckpointNamesTheContactLaw) {
  Simulation simulation = small_relaxed_crystal();
  simulation.start_shear({/*shear_rate=*/5.0, /*friction=*/0.1});
  EXPECT_EQ(simulation.checkpoint().texts.at("contact_law"), "hertz_mindlin_tsuji");
  EXPECT_FALSE(simulation.checkpoint().integers.contains("frictional"));
  simulation.start_shear({/*shear_rate=*/5.0, /*friction=*/0.0});
  EXPECT_EQ(simulation.checkpoint().texts.at("contact_law"), "hertz_tsuji");
}

TEST(CheckpointRestore, UnknownContactLawIsRefused) {
  Simulation simulation(small_crystal_scene());
  simulation.start_relaxation();
  Checkpoint checkpoint = simulation.checkpoint();
  checkpoint.texts["contact_law"] = "linear_spring";
  Simulation restored(small_crystal_scene());
  EXPECT_THROW(restored.restore(checkpoint), std::invalid_argument);
}

TEST(CheckpointRestore, FormatTwoCheckpointContinuesBitForBit) {
  Simulation frictional = small_relaxed_crystal();
  frictional.start_shear({/*shear_rate=*/5.0, /*friction=*/0.1});
  frictional.advance(1237);
  ASSERT_EQ(frictional.contact_law(), ContactLawKind::hertz_mindlin_tsuji);
  expect_converted_checkpoint_continues(frictional, as_format_2);

  Simulation frictionless = small_relaxed_crystal();
  frictionless.start_shear({/*shear_rate=*/5.0, /*friction=*/0.0});
  frictionless.advance(1237);
  ASSERT_EQ(frictionless.contact_law(), ContactLawKind::hertz_tsuji);
  expect_converted_checkpoint_continues(frictionless, as_format_2);
}

TEST(CheckpointRestore, FormatOneCheckpointContinuesBitForBit) {
  Simulation original = small_relaxed_crystal();
  original.start_shear({/*shear_rate=*/5.0, /*friction=*/0.1});
  original.advance(1237);
  expect_converted_checkpoint_continues(original, as_format_1);
}

TEST(CheckpointRestore, NewerFormatIsRefused) {
  Simulation simulation(small_crystal_scene());
  simulation.start_relaxation();
  Checkpoint checkpoint = simulation.checkpoint();
  checkpoint.integers["format"] = {checkpoint_format + 1};
  Simulation restored(small_crystal_scene());
  EXPECT_THROW(restored.restore(checkpoint), std::invalid_argument);
}

TEST(CheckpointRestore, RelaxationContinuesBitForBit) {
  Simulation original(small_crystal_scene());
  original.start_relaxation();
  original.advance(1500);
  const Checkpoint checkpoint = original.checkpoint();
  const std::vector<Observables> continued = run(original, 1500);

  Simulation restored(small_crystal_scene());
  restored.restore(checkpoint);
  const std::vector<Observables> resumed = run(restored, 1500);
  expect_same_state(original, restored);
  expect_same_records(continued, resumed);
}

}  // namespace
}  // namespace orowan::kernel::test
