#include "lammps_input_script.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "kernel/material.hpp"

namespace orowan::reference {
namespace {

std::string top_wall_fixes(const LammpsJob& job) {
  switch (job.protocol) {
    case kernel::WallProtocol::frozen:
      return "# top wall frozen: not integrated\n";
    case kernel::WallProtocol::relaxation:
      return "# top wall: rigid in x under the mean x force on its atoms, fixed in y, no spin\n"
             "fix             top_wall_mean_force top_wall aveforce 0.0 NULL NULL\n"
             "fix             top_wall_fixed_y top_wall setforce NULL 0.0 0.0\n"
             "fix             top_wall_integrate top_wall nve\n";
    case kernel::WallProtocol::shear:
      return fmt::format(
          "# top wall sheared at v_w = shear_rate H, position from the step count\n"
          "fix             top_wall_shear top_wall move linear {:.17g} 0 0\n",
          job.shear_rate * job.box.height);
  }
  return {};
}

std::string observable_output(const LammpsJob& job) {
  if (job.observable_interval <= 0) return {};
  return fmt::format(
      "compute         particle_stress mobile stress/atom NULL\n"
      "compute         mobile_stress mobile reduce sum c_particle_stress[1] "
      "c_particle_stress[2] c_particle_stress[4]\n"
      "compute         particle_contacts all contact/atom\n"
      "compute         mobile_contacts mobile reduce sum c_particle_contacts\n"
      // The contact force on the top wall (fix move leaves its atoms' forces alone) and the
      // mobile particles' translational and rotational kinetic energy.
      "compute         top_wall_force top_wall reduce sum fx\n"
      "compute         mobile_translation mobile ke\n"
      "compute         mobile_rotation mobile erotate/sphere\n"
      "variable        volume equal {volume:.17g}\n"
      "variable        sigma_xx equal -c_mobile_stress[1]/v_volume\n"
      "variable        sigma_yy equal -c_mobile_stress[2]/v_volume\n"
      "variable        sigma_xy equal -c_mobile_stress[3]/v_volume\n"
      "fix             observables all ave/time {k} 1 {k} v_sigma_xx v_sigma_yy v_sigma_xy "
      "c_mobile_contacts c_top_wall_force c_mobile_translation c_mobile_rotation "
      "file {file} format \" %.17g\"\n",
      fmt::arg("volume", job.box.volume()), fmt::arg("k", job.observable_interval),
      fmt::arg("file", lammps_observables_file_name));
}

std::string snapshot_dumps(const LammpsJob& job) {
  std::string dumps;
  for (const long step : job.snapshot_steps) {
    if (step < 1 || step > job.steps) {
      throw std::invalid_argument(fmt::format(
          "LAMMPS snapshot step {}: must be in [1, {}] (the run's steps)", step, job.steps));
    }
    // The dump's next step: s until it is written, then one beyond any run's end.
    dumps += fmt::format(
        "variable        snapshot_at_{s} equal \"{s} + (step >= {s}) * 1000000000000\"\n"
        "dump            snapshot_{s} all custom 1 {file} id x y vx vy omegaz fx fy tqz\n"
        "dump_modify     snapshot_{s} every v_snapshot_at_{s} sort id format float %.17g\n",
        fmt::arg("s", step), fmt::arg("file", lammps_snapshot_file_name(step)));
  }
  return dumps;
}

}  // namespace

std::string lammps_snapshot_file_name(long step) {
  return fmt::format("snapshot.{}.txt", step);
}

std::string lammps_input_script(const LammpsJob& job) {
  const kernel::Material& material = job.scene.material;
  const double skin = job.scene.skin_fraction * material.diameter;
  return fmt::format(
      "# Written by orowan (reference/lammps_input_script.cpp): the kernel's scene for LAMMPS.\n"
      "units           si\n"
      "dimension       2\n"
      "boundary        p f p\n"
      "atom_style      sphere\n"
      "atom_modify     map array\n"
      "newton          {newton}\n"
      "comm_modify     vel yes\n"
      "read_data       {data}\n"
      "group           mobile type 1\n"
      "group           bottom_wall type 2\n"
      "group           top_wall type 3\n"
      "pair_style      granular\n"
      "pair_coeff      * * hertz/material {E:.17g} {e:.17g} {nu:.17g} damping tsuji "
      "tangential mindlin NULL 1.0 {mu:.17g}\n"
      "neighbor        {skin:.17g} bin\n"
      "neigh_modify    delay 0 every 1 check yes exclude type 2 2 exclude type 3 3 "
      "exclude type 2 3\n"
      "timestep        {dt:.17g}\n"
      "fix             integrate mobile nve/sphere\n"
      "{top_wall}"
      "fix             planar all enforce2d\n"
      "{observables}"
      "{dumps}"
      "thermo_style    custom step\n"
      "thermo          {steps}\n"
      "run             {steps}\n",
      fmt::arg("newton", job.newton_pair ? "on" : "off"), fmt::arg("data", lammps_data_file_name),
      fmt::arg("E", material.youngs_modulus), fmt::arg("e", job.scene.restitution),
      fmt::arg("nu", material.poisson_ratio), fmt::arg("mu", job.friction), fmt::arg("skin", skin),
      fmt::arg("dt", job.scene.time_step), fmt::arg("top_wall", top_wall_fixes(job)),
      fmt::arg("observables", observable_output(job)), fmt::arg("dumps", snapshot_dumps(job)),
      fmt::arg("steps", job.steps));
}

}  // namespace orowan::reference
