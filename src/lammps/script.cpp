// The input script, manifest, run.sh and README of a LAMMPS run folder. The commands
// and their arguments are those of the LAMMPS manual (29 Sep 2021); each block names
// its manual page.
#include "rockshed/core/error.hpp"
#include "rockshed/dem/body.hpp"
#include "rockshed/dem/contact_law.hpp"
#include "rockshed/dem/guards.hpp"
#include "run_folder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rockshed::lammps {

namespace {

bool kinematic_block(const ScriptInputs& in) {
    return in.params->mode == dem::LoadingMode::ConstantVelocity;
}

// The mass a type enters m_eff with [kg]: boundary infinite (never integrated, as the
// embedded DEM's fixed bodies), the block its mass (infinite when its velocity is
// prescribed, as a kinematic body), a clump class its representative.
double type_mass(const ScriptInputs& in, int type) {
    if (type == 1 || (type == 2 && kinematic_block(in)))
        return std::numeric_limits<double>::infinity();
    if (type == 2)
        return in.block_mass;
    return in.class_mass[static_cast<std::size_t>(type - 3)];
}

// pair_style granular (manual: pair_style granular): normal `hooke k_n eta_n`,
// `tangential linear_history k_t x_gamma_t mu_s`, `damping velocity` (the normal
// dashpot force is -eta_n v_n, the tangential one x_gamma_t eta_n v_t), and
// `limit_damping` (the total normal force never pulls: NoTension::TotalForce).
// eta_n = 2 h_n √(m_eff k_n) with m_eff of the pair's type masses (contact_law.hpp);
// x_gamma_t = c_s / c_n = h_s √k_s / (h_n √k_n) for every pair.
std::string pair_coefficients(const ScriptInputs& in) {
    const dem::ContactMaterial& m = in.world->material;
    if (!(m.normal_damping_ratio > 0.0) && m.shear_damping_ratio > 0.0)
        throw ParameterError("shear_damping_ratio",
                             "LAMMPS's tangential dashpot is a multiple of the normal one: "
                             "a shear dashpot without a normal one cannot be written");
    const double xgt = m.normal_damping_ratio > 0.0
                           ? m.shear_damping_ratio * std::sqrt(m.shear_stiffness) /
                                 (m.normal_damping_ratio * std::sqrt(m.normal_stiffness))
                           : 0.0;
    const std::string limit = m.no_tension == dem::NoTension::TotalForce ? " limit_damping" : "";
    std::string t = "pair_style granular\n";
    for (int i = 1; i <= in.sand_types_last; ++i)
        for (int j = i; j <= in.sand_types_last; ++j) {
            const double meff = dem::effective_mass(1.0 / type_mass(in, i), 1.0 / type_mass(in, j));
            const double eta =
                dem::dashpot_coefficient(m.normal_damping_ratio, meff, m.normal_stiffness);
            t += fmt::format("pair_coeff {} {} hooke {} {} tangential linear_history {} {} {} "
                             "damping velocity{}\n",
                             i, j, m.normal_stiffness, eta, m.shear_stiffness, xgt,
                             m.friction_coefficient, limit);
        }
    return t;
}

std::string header_text(const ScriptInputs& in) {
    const dem::WorldSettings& ws = *in.world;
    const double skin = ws.verlet_skin > 0.0 ? ws.verlet_skin : 0.005;
    // rigid/small needs ghosts as far as the farthest atom of a body from its owner
    // (manual: fix rigid/small, "comm_modify cutoff"): the block's extent from it.
    const double ghost = in.block_extent + skin;
    std::string t;
    t += "# rockshed block scene (docs/dem.md \"LAMMPS engine\"); SI units, 2D, per metre "
         "of depth\n";
    t += "units si\ndimension 2\n";
    t += "boundary f m p\n"; // x: fixed box; y: shrink-wrapped (the block rebounds); z periodic
    t += "atom_style sphere\natom_modify map array\nprocessors * * 1\n";
    t += "fix rockshed_mol all property/atom mol i_bin ghost yes\n";
    t += fmt::format("read_data {} fix rockshed_mol NULL Molecules\n", data_file);
    t += fmt::format("group base id {}:{}\n", in.base_first, in.base_last);
    if (in.wall_last >= in.wall_first)
        t += fmt::format("group walls id {}:{}\n", in.wall_first, in.wall_last);
    else
        t += "group walls empty\n";
    t += "group boundary type 1\ngroup block type 2\n";
    t += fmt::format("group sand type 3:{}\ngroup mobile type 2:{}\n", in.sand_types_last,
                     in.sand_types_last);
    // Masses ρ π r² · 1 m (manual: set, density/disc), as dem::mass_properties.
    t += fmt::format("set group sand density/disc {}\n", in.sand_density);
    t += fmt::format("set group boundary density/disc {}\n", in.sand_density);
    t += fmt::format("set group block density/disc {}\n", in.setup->block.density);
    t += "comm_modify vel yes cutoff " + fmt::format("{}\n", ghost);
    // The embedded DEM's Verlet skin; no pairs inside a body nor between fixed discs.
    t += fmt::format("neighbor {} bin\n", skin);
    t += "neigh_modify delay 0 every 1 check yes exclude molecule/intra all exclude type 1 1\n";
    return t;
}

std::string probes_text(const ScriptInputs& in) {
    const dem::WorldSettings& ws = *in.world;
    const double g = std::hypot(ws.gravity_x, ws.gravity_y);
    const double total_mass = in.cushion_mass + in.block_mass;
    std::string t;
    // Contact forces: per-atom f after the step holds pair + gravity (fix gravity); the
    // block's contact force is Σ fy − M g_y, the boundary has no gravity (manual: compute
    // property/atom, compute reduce, variable).
    t += "compute rockshed_fy all property/atom fy\n";
    t += "compute rockshed_fy_block block reduce sum c_rockshed_fy\n";
    t += "compute rockshed_fy_base base reduce sum c_rockshed_fy\n";
    t += "compute rockshed_fy_walls walls reduce sum c_rockshed_fy\n";
    t += "compute rockshed_radius block property/atom radius\n";
    t += "variable rockshed_bottom atom y-c_rockshed_radius\n";
    t += "compute rockshed_lowest block reduce min v_rockshed_bottom\n";
    t += "compute rockshed_ke mobile ke\n";
    t += fmt::format("variable fblock equal c_rockshed_fy_block-({})*({})\n", in.block_mass,
                     ws.gravity_y);
    t += "variable fbase equal -c_rockshed_fy_base\nvariable fwalls equal -c_rockshed_fy_walls\n";
    t += "variable bx equal xcm(block,x)\nvariable by equal xcm(block,y)\n";
    t += "variable bvy equal vcm(block,y)\n";
    // Free bodies' kinetic energy (rotation included) + potential energy above the
    // guard's floor (fix gravity's scalar is Σ m g h, manual: fix gravity).
    t += fmt::format("variable energy equal c_rockshed_ke+f_rockshed_gravity-({})*({})*({})\n",
                     total_mass, g, in.floor);
    t += fmt::format("variable penetration equal {}-c_rockshed_lowest\n", in.setup->contact_level);
    // The base force per strip (manual: compute chunk/atom, compute reduce/chunk): the
    // bin of each base disc is its i_bin (1-based) from the data file, as dem::bin_base.
    t += "compute rockshed_bin base property/atom i_bin\n";
    t += "compute rockshed_chunk base chunk/atom c_rockshed_bin nchunk once ids once\n";
    t += "compute rockshed_bin_fy base reduce/chunk rockshed_chunk sum c_rockshed_fy\n";
    // Every step (manual: fix ave/time with Nevery = Nrepeat = Nfreq = 1).
    t += fmt::format("fix rockshed_steps all ave/time 1 1 1 v_fblock v_fbase v_fwalls v_bx v_by "
                     "v_bvy v_penetration v_energy file {} format \" %.17g\"\n",
                     steps_output);
    t += fmt::format("fix rockshed_bins all ave/time 1 1 1 c_rockshed_bin_fy mode vector file {} "
                     "format \" %.17g\"\n",
                     bins_output);
    return t;
}

} // namespace

GuardBox guard_box(const dem::Packing& packing, const dem::BodyDef& block) {
    GuardBox box;
    box.x_lo = box.y_lo = std::numeric_limits<double>::infinity();
    box.x_hi = -box.x_lo;
    double d_max = 0.0;
    for (const dem::DiscDef& d : block.discs)
        d_max = std::max(d_max, 2.0 * d.radius);
    for (const dem::BodyDef& b : packing.bodies) {
        for (const dem::DiscDef& d : b.discs)
            d_max = std::max(d_max, 2.0 * d.radius);
        if (b.motion == dem::Motion::Free)
            continue;
        const dem::MassProperties m = dem::mass_properties(b.discs, b.density);
        box.x_lo = std::min(box.x_lo, m.cx), box.x_hi = std::max(box.x_hi, m.cx);
        box.y_lo = std::min(box.y_lo, m.cy);
    }
    box.margin = dem::GuardLimits{}.box_margin_diameters * d_max;
    return box;
}

std::string script_text(const ScriptInputs& in) {
    const dem::WorldSettings& ws = *in.world;
    const dem::SceneParams& p = *in.params;
    const double g = std::hypot(ws.gravity_x, ws.gravity_y);
    const long long thermo = in.thermo_intervals * std::llround(p.output_interval / ws.time_step);
    std::string t = header_text(in);
    t += pair_coefficients(in);
    t += fmt::format("timestep {}\n", ws.time_step);
    // Gravity on the free bodies only (manual: fix gravity); the clumps and the block as
    // rigid bodies with the embedded DEM's masses, centres, inertias and velocities
    // (manual: fix rigid/small, infile); the boundary is in no integrating fix. The
    // cushion settles first with the block held (ExportSettings::settle_time); the
    // step count restarts at the launch (manual: reset_timestep).
    t += fmt::format("fix rockshed_gravity mobile gravity {} vector {} {} 0\n", g, ws.gravity_x / g,
                     ws.gravity_y / g);
    t += fmt::format("fix rockshed_sand sand rigid/small molecule infile {}\n", bodies_file);
    // The settling's drag (manual: fix viscous), off at the launch.
    t += fmt::format("fix rockshed_settle sand viscous {}\n", in.settle_damping);
    t += "fix rockshed_2d all enforce2d\n";
    t += "thermo_style custom step time\n";
    t += fmt::format("run {}\nunfix rockshed_settle\nreset_timestep 0\nunfix rockshed_2d\n",
                     in.settle_steps);
    if (kinematic_block(in)) // the prescribed velocity (manual: fix move, linear)
        t += fmt::format("fix rockshed_block block move linear 0 {} 0\n", -p.velocity);
    else
        t += fmt::format("fix rockshed_block block rigid/small molecule infile {}\n", block_file);
    t += "fix rockshed_2d all enforce2d\n"; // after every rigid fix (manual: fix enforce2d)
    t += probes_text(in);
    // Progress: the time after the launch (the step count restarts there; `time` does not).
    t += fmt::format("variable launch_time equal step*{}\n", ws.time_step);
    t += "thermo_style custom step v_launch_time v_fblock v_penetration v_bvy v_fbase\n";
    t += fmt::format("thermo {}\nthermo_modify norm no lost error\n", thermo);
    t += fmt::format("run {}\n", in.steps);
    t += fmt::format("print \"rockshed: run complete, {} steps\" file {}\n", in.steps, done_output);
    return t;
}

std::string manifest_text(const ScriptInputs& in, const dem::Packing& packing,
                          const ExportInfo& info) {
    std::string t = "rockshed-lammps-run 1\n";
    t += "packing_key " + dem::packing_key(packing.params) + "\n";
    t += fmt::format("time_step {}\nsteps {}\nend_time {}\nsettle_steps {}\n", in.world->time_step,
                     in.steps, in.end_time, in.settle_steps);
    t += fmt::format("atoms {}\nblock_mass {}\ncontact_level {}\n", info.atoms, in.block_mass,
                     in.setup->contact_level);
    t += fmt::format("base_bins {}\nbase_bin_width {}\nfloor {}\n", in.setup->base_bins,
                     in.setup->base_bin_width, in.floor);
    // The scene (import.hpp: manifest_differences names any that differ from a case's).
    const dem::SceneParams& p = *in.params;
    const dem::ContactMaterial& m = in.world->material;
    t += fmt::format("mode {}\nvelocity {}\noutput_interval {}\naverage_window {}\n",
                     p.mode == dem::LoadingMode::FreeFall ? "free_fall" : "constant_velocity",
                     p.velocity, p.output_interval, p.average_window);
    t += fmt::format("block_width {}\nblock_atoms {}\ncushion_width {}\ncushion_thickness {}\n",
                     in.setup->info.block_width, info.block_atoms, in.setup->info.cushion_width,
                     in.setup->info.cushion_thickness);
    t += fmt::format("normal_stiffness {}\nshear_stiffness {}\nnormal_damping_ratio {}\n"
                     "shear_damping_ratio {}\nfriction {}\n",
                     m.normal_stiffness, m.shear_stiffness, m.normal_damping_ratio,
                     m.shear_damping_ratio, m.friction_coefficient);
    return t;
}

std::string run_script_text() {
    return R"sh(#!/bin/sh
# Runs this folder with LAMMPS: N ranks (N=1 by default) through mpirun, the binary
# from $ROCKSHED_LAMMPS or lmp on PATH. Outputs land in this folder (README.md).
set -e
cd "$(dirname "$0")"
LMP=${ROCKSHED_LAMMPS:-lmp}
N=${N:-1}
if [ "$N" -gt 1 ]; then
  extra="--oversubscribe"
  [ "$(id -u)" = 0 ] && extra="$extra --allow-run-as-root"
  exec mpirun $extra -np "$N" "$LMP" -in in.rockshed -log log.lammps
fi
exec "$LMP" -in in.rockshed -log log.lammps
)sh";
}

std::string readme_text(const ScriptInputs& in, const ExportInfo& info) {
    std::string t = "# rockshed block scene for LAMMPS\n\n";
    t += "Written by `rockshed dem export CASE --engine lammps`; the physics and the choices are "
         "in rockshed's docs/dem.md, section \"LAMMPS engine\".\n\n";
    t += "## Run\n\n    sh run.sh            # 1 rank\n    N=2 sh run.sh        # 2 ranks "
         "through mpirun\n    ROCKSHED_LAMMPS=/path/to/lmp sh run.sh\n\n"
         "then `rockshed dem import .` reads the outputs back into rockshed's report.\n\n";
    t += "Needs LAMMPS 29 Sep 2021 or later with the packages GRANULAR (pair_style granular), "
         "RIGID (fix rigid/small) and MOLECULE (molecule IDs): the Debian 12 package `lammps`.\n\n";
    t += "## Units and scene\n\n`units si`, `dimension 2`: metres, seconds, kilograms, newtons; a "
         "disc is 1 m deep, so forces are N per metre of depth and masses kg per metre.\n\n";
    t += fmt::format("- {} atoms: {} boundary discs (type 1, fixed), {} discs in {} clumps "
                     "(types 3..{}, rigid bodies by molecule ID), {} block discs (type 2, one "
                     "rigid body)\n",
                     info.atoms, info.boundary_atoms, info.sand_atoms, info.clumps,
                     in.sand_types_last, info.block_atoms);
    t += fmt::format("- cushion mass {} kg, block mass {} kg, launch velocity {} m/s downward\n",
                     info.cushion_mass, in.block_mass, in.params->velocity);
    t += fmt::format("- time step {} s; {} steps of the cushion settling (with a viscous drag, "
                     "the block held), "
                     "then {} steps ({} s) after the launch; the outputs start at the launch "
                     "(step 0)\n\n",
                     in.world->time_step, in.settle_steps, in.steps, in.end_time);
    t += "## Files\n\n";
    t += "| file | what |\n|---|---|\n";
    t += "| in.rockshed | the input script |\n| data.rockshed | atoms (atom_style sphere) and "
         "their molecule IDs and base bins (Molecules section) |\n";
    t += "| bodies.rockshed, block.rockshed | mass, centre, inertia and velocity of every clump, "
         "and of the block (fix rigid/small infile) |\n";
    t += "| packing.rockshed | rockshed's packing file of the cushion |\n| rockshed.run | what "
         "rockshed checks on import (packing key, steps, block mass, contact level) |\n";
    t += "| steps.txt | written by LAMMPS: one line per step, see below |\n";
    t += "| bins.txt | written by LAMMPS: per step, the force on the base discs of each strip |\n";
    t += "| done.txt | written by LAMMPS when the run completed |\n| log.lammps | LAMMPS's log "
         "|\n\n";
    t += "steps.txt columns: step, block contact force F_f [N/m] (upward, gravity excluded), "
         "base force F_t [N/m] (downward on the base discs), side-wall force [N/m] "
         "(downward), block centre x [m], block centre y [m], block velocity v_y [m/s] (up "
         "positive), penetration S [m] (the contact level less the block's lowest point y - r), "
         "kinetic + potential energy of the "
         "free bodies above the guard floor [J/m].\n\n";
    t += fmt::format("bins.txt: per step a line `step {}` then one line per strip `i Σfy` "
                     "(i = 1..{}, strips of {} m from x = 0; fy [N/m] is upward, the base force "
                     "is its opposite).\n",
                     in.setup->base_bins, in.setup->base_bins, in.setup->base_bin_width);
    return t;
}

} // namespace rockshed::lammps
