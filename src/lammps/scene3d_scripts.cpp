// The LAMMPS inputs of a 3D scene as text (docs/lammps-3d.md "Run folder"). Commands
// and their arguments: the LAMMPS manual pages of the same names (version 29 Sep 2021).
#include "rockshed/core/units.hpp"
#include "rockshed/lammps/scene3d.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace rockshed::lammps {

namespace {

using rockshed::units::standard_gravity;

/// Types: the K size classes 1..K, then the base, the walls, the block.
struct Types {
    int classes, base, walls, block;
    explicit Types(int k) : classes(k), base(k + 1), walls(k + 2), block(k + 3) {}
};

/// The x/y range of the box: [0, W], widened by one fixed sphere on each side with walls.
double box_margin(const Scene3dDefinition& def, const Scene3dDerived& dv) {
    return def.sides == SideBoundary::FixedSpheres ? dv.base_spacing : 0.0;
}

/// hooke + linear_history + Coulomb with friction mu (pair_style granular manual page):
/// k_n, η_n0 of damping mass_velocity, k_t, x_γ,t, μ; limit_damping: the normal force
/// never pulls (2D: NoTension::TotalForce, docs/dem.md "Contact law"). The cutoff is
/// explicit, the largest sum of two radii: after read_restart LAMMPS 29 Sep 2021 takes
/// it as 0 otherwise, and makes no ghost atoms (no periodic images).
/// With rolling_mu > 0 a rolling resistance, `rolling sds k_R γ_R μ_R` (the same page).
std::string pair_coeff(const Scene3dDefinition& def, const Scene3dDerived& dv, double mu,
                       double rolling_mu = 0.0) {
    const double cutoff = std::max({def.d_max, dv.base_spacing, def.block.sphere_diameter});
    const std::string rolling = rolling_mu > 0.0
                                    ? fmt::format("rolling sds {} {} {} ", dv.rolling_stiffness,
                                                  dv.rolling_damping, rolling_mu)
                                    : std::string();
    return fmt::format("pair_coeff      * * hooke {} {} tangential linear_history {} {} {} "
                       "{}damping mass_velocity limit_damping cutoff {}\n",
                       dv.normal_stiffness, dv.normal_damping, dv.shear_stiffness,
                       dv.tangential_damping_ratio, mu, rolling, cutoff);
}

std::string header(const Scene3dDefinition& def, const Scene3dDerived& dv, const char* what) {
    return fmt::format(
        "# rockshed 3D scene: {} (generated: change the definition, not this file;\n"
        "# docs/lammps-3d.md). LAMMPS 29 Sep 2021 (Debian 20220106), GRANULAR, RIGID, units si.\n"
        "# W = {} m, T = {} m, d = {} .. {} m in {} classes, rho_s = {} kg/m3, target e = {}\n"
        "# k_n = {} N/m, k_s = {} N/m, h = {}, mu = {}, mu_dep = {}{}, dt = {} s (crit {} s)\n"
        "# block: M = {} kg, v0 = {} m/s, sphere d_b = {} m; sides {}; seed {}\n",
        what, def.cushion_width, def.thickness, def.d_min, def.d_max, def.size_classes,
        def.grain_density, def.target_void_ratio, dv.normal_stiffness, dv.shear_stiffness,
        def.damping_ratio, def.friction, dv.deposition.friction,
        dv.deposition.rolling_friction > 0.0
            ? fmt::format(", mu_roll_dep = {}", dv.deposition.rolling_friction)
            : std::string(),
        dv.time_step, dv.critical_time_step, def.block.mass, def.block.velocity,
        def.block.sphere_diameter,
        def.sides == SideBoundary::Periodic ? "periodic" : "fixed-sphere walls", def.seed);
}

/// Neighbour settings shared by both scripts: no pairs between fixed spheres.
/// The skin: a quarter of the smallest grain, and in the impact at least what a grain
/// thrown at 3 v0 covers in two steps (no dangerous neighbour builds).
std::string neighbours(const Scene3dDefinition& def, const Scene3dDerived& dv, bool impact) {
    const double skin =
        std::max(0.25 * def.d_min, impact ? 6.0 * def.block.velocity * dv.time_step : 0.0);
    return fmt::format("neighbor        {} bin\n"
                       "neigh_modify    delay 0 every 1 check yes exclude group fixed fixed\n",
                       skin);
}

std::string pour_setup(const Scene3dDefinition& def, const Scene3dDerived& dv, const Types& t) {
    const double W = def.cushion_width, m = box_margin(def, dv), a = dv.base_spacing;
    const bool walls = def.sides == SideBoundary::FixedSpheres;
    std::string s = fmt::format(
        "units           si\natom_style      sphere\ndimension       3\n"
        "boundary        {} f\nnewton          on\ncomm_modify     vel yes\nprocessors      * * 1\n"
        "region          box block {} {} {} {} {} {} units box\ncreate_box      {} box\n"
        "# the base: a square lattice of fixed spheres of diameter {} m, tops at z = 0\n"
        "lattice         sc {} origin 0.5 0.5 0.5\n"
        "region          base block {} {} {} {} {} 0 units box\ncreate_atoms    {} region base\n",
        walls ? "f f" : "p p", -m, W + m, -m, W + m, -a, dv.box_top, t.block, a, a, -m, W + m, -m,
        W + m, -a, t.base);
    if (walls)
        s += fmt::format(
            "# the side walls: one layer of fixed spheres on each side, up to the pour's top\n"
            "region          wx0 block {0} 0 {0} {1} 0 {2} units box\n"
            "region          wx1 block {3} {1} {0} {1} 0 {2} units box\n"
            "region          wy0 block 0 {3} {0} 0 0 {2} units box\n"
            "region          wy1 block 0 {3} {3} {1} 0 {2} units box\n"
            "region          walls union 4 wx0 wx1 wy0 wy1\ncreate_atoms    {4} region walls\n",
            -a, W + a, dv.fill_height + dv.grain_spacing, W, t.walls);
    s += fmt::format(
        "# the grains: a cubic lattice of spacing {} m ({} x {} x {} sites), class 1 first\n"
        "lattice         sc {} origin 0.5 0.5 0.5\n"
        "region          fill block 0 {} 0 {} 0 {} units box\ncreate_atoms    1 region fill\n",
        dv.grain_spacing, dv.grain_columns, dv.grain_columns, dv.grain_layers, dv.grain_spacing, W,
        W, dv.fill_height);
    // Equal counts per class: class k keeps 1/(K−k+1) of what is left, the rest moves on
    // (set type/fraction draws by atom, independent of the processor count).
    for (int k = 1; k < t.classes; ++k)
        s += fmt::format("set             type {} type/fraction {} {} {}\n", k, k + 1,
                         static_cast<double>(t.classes - k) / (t.classes - k + 1), def.seed + k);
    s += fmt::format("group           sand type 1:{}\ngroup           base type {}\n"
                     "group           walls type {}\ngroup           fixed type {}:{}\n",
                     t.classes, t.base, t.walls, t.base, t.walls);
    for (int k = 1; k <= t.classes; ++k)
        s += fmt::format("set             type {} diameter {}\n", k, dv.class_diameters[k - 1]);
    // Fixed spheres 1e6 times denser: m_eff of a grain on them is the grain's mass, as
    // against an immovable wall (2D: fixed discs have infinite mass in m_eff).
    s += fmt::format(
        "set             group sand density {}\nset             group fixed diameter {}\n"
        "set             group fixed density {}\n",
        def.grain_density, a, 1.0e6 * def.grain_density);
    return s;
}

std::string settle_report(const Scene3dDefinition& def) {
    const double margin = std::max(0.1, def.d_max), W = def.cushion_width;
    const bool walls = def.sides == SideBoundary::FixedSpheres;
    const double x0 = walls ? margin : 0.0, x1 = walls ? W - margin : W;
    const double z0 = margin, z1 = def.thickness - margin;
    const double volume = (x1 - x0) * (x1 - x0) * (z1 - z0);
    std::string s = fmt::format(
        "# the report: a window {0} m inside the walls (periodic: the whole width), base and top\n"
        "variable        speed atom sqrt(vx*vx+vy*vy+vz*vz)\ncompute         rad sand "
        "property/atom radius\nvariable        ztop atom z+c_rad\n"
        "variable        mwin atom mass*(x>={1})*(x<{2})*(y>={1})*(y<{2})*(z>={3})*(z<{4})\n"
        "compute         vmax sand reduce max v_speed\ncompute         zmax sand reduce max "
        "v_ztop\n"
        "compute         mwin sand reduce sum v_mwin\ncompute         fbase base reduce sum fz\n"
        "compute         kesand sand ke\n"
        "compute         fwall walls reduce sum fz\n",
        margin, x0, x1, z0, z1);
    s +=
        "thermo_style    custom step time atoms ke c_vmax c_zmax c_fbase c_fwall c_mwin c_kesand\n";
    s += fmt::format("run             {}\n", derive(def).settle_steps);
    const char* rows[] = {"rockshed-lammps3d-settle 1",       "sand_spheres $(count(sand))",
                          "sand_mass_kg $(mass(sand):%.17g)", "base_force_N $(-c_fbase:%.17g)",
                          "wall_force_N $(-c_fwall:%.17g)",   "max_speed_m_s $(c_vmax:%.17g)",
                          "surface_height_m $(c_zmax:%.17g)", "kinetic_energy_J $(c_kesand:%.17g)"};
    for (const char* r : rows)
        s += fmt::format("print           \"{}\" {} settle_report.txt screen no\n", r,
                         r == rows[0] ? "file" : "append");
    s += fmt::format("print           \"window_dry_density_kg_m3 $(c_mwin/{0}:%.17g)\" append "
                     "settle_report.txt screen no\n"
                     "print           \"window_void_ratio $({1}*{0}/c_mwin-1:%.17g)\" append "
                     "settle_report.txt screen no\n"
                     "print           \"end\" append settle_report.txt screen no\n",
                     volume, def.grain_density);
    return s;
}

} // namespace

std::string pour_script(const Scene3dDefinition& def) {
    const Scene3dDerived dv = derive(def);
    const Types t(def.size_classes);
    std::string s = header(def, dv, "pour and settle") + pour_setup(def, dv, t);
    const DepositionLevers& dep = dv.deposition;
    s += "pair_style      granular\n" + pair_coeff(def, dv, dep.friction, dep.rolling_friction) +
         neighbours(def, dv, false);
    // Without a rolling resistance, the text of the pour before the aimed one (the recorded
    // studies' cushions are cached by it).
    const std::string what =
        dep.rolling_friction > 0.0 || def.deposition == Deposition::Aimed
            ? fmt::format("# deposition with mu_dep = {} and a rolling resistance mu_roll = {}{} "
                          "({} s)\n",
                          dep.friction, dep.rolling_friction,
                          def.deposition == Deposition::Aimed
                              ? fmt::format(", aimed at e = {} (docs/lammps-3d.md \"Void "
                                            "ratio\")",
                                            def.target_void_ratio)
                              : std::string(),
                          def.deposition_time)
            : fmt::format("# deposition with the friction lowered to mu_dep ({} s)\n",
                          def.deposition_time);
    s += fmt::format("timestep        {}\nfix             grav sand gravity {} vector 0 0 -1\n"
                     "fix             move sand nve/sphere\n"
                     "thermo_style    custom step time atoms ke\nthermo          {}\n{}"
                     "run             {}\n",
                     dv.time_step, standard_gravity, std::max<long long>(1, dv.settle_steps / 4),
                     what, dv.deposition_steps);
    s += fmt::format(
        "# the trim: grains with the centre above T go, wall spheres above T + d_max go\n"
        "region          above block INF INF INF INF {} INF units box\ngroup           above "
        "region above\n"
        "group           trim intersect sand above\ndelete_atoms    group trim\n"
        "region          wallabove block INF INF INF INF {} INF units box\n"
        "group           wallabove region wallabove\ngroup           trimw intersect walls "
        "wallabove\n"
        "delete_atoms    group trimw\ngroup           above delete\ngroup           trim delete\n"
        "group           wallabove delete\ngroup           trimw delete\n"
        "# settling with the production friction{} ({} s)\n",
        def.thickness, def.thickness + def.d_max,
        dep.rolling_friction > 0.0 ? ", without the rolling resistance" : "", def.settle_time);
    s += pair_coeff(def, dv, def.friction) + settle_report(def);
    s += "write_restart   settled.restart\n";
    return s;
}

std::string resettle_script(const Scene3dDefinition& def, const ResettleRamp& ramp) {
    const Scene3dDerived dv = derive(def);
    std::string s = header(def, dv, "re-settle at this stiffness") +
                    "processors      * * 1\nread_restart    soft.restart\nreset_timestep  0\n"
                    "comm_modify     vel yes\n";
    // The restart keeps the groups, the pair style and the contact histories; each
    // pair_coeff below changes k_n, k_s and the dashpots of every contact (the overlaps
    // stay, so a sudden 9-fold k_n throws the cushion up: the ramp is geometric in c).
    s += pair_coeff(def, dv, def.friction) + neighbours(def, dv, false);
    const long long stage_steps =
        std::max<long long>(1, std::llround(ramp.time / ramp.stages / dv.time_step));
    s += fmt::format("timestep        {}\nfix             grav sand gravity {} vector 0 0 -1\n"
                     "fix             move sand nve/sphere\nthermo_style    custom step time "
                     "atoms ke\nthermo          {}\n"
                     "# the ramp: c from {} to {} m/s in {} stages of {} steps, with a drag\n"
                     "# -gamma v on every grain, gamma = mean grain mass / {} s (fix viscous\n"
                     "# manual page): the cushion's bounce mode is barely damped by its contacts\n"
                     "fix             damp sand viscous {}\n",
                     dv.time_step, standard_gravity, stage_steps, ramp.from_wave_speed,
                     def.wave_speed, ramp.stages, stage_steps, ramp.damping_time,
                     2.0 * dv.reference_mass / ramp.damping_time);
    for (int i = 1; i < ramp.stages; ++i) {
        Scene3dDefinition d = def;
        d.wave_speed = ramp.from_wave_speed * std::pow(def.wave_speed / ramp.from_wave_speed,
                                                       static_cast<double>(i) / ramp.stages);
        s += pair_coeff(d, derive(d), def.friction) +
             fmt::format("run             {}\n", stage_steps);
    }
    s += pair_coeff(def, dv, def.friction) +
         fmt::format("run             {}\n# held at the new stiffness, damped ({} s)\n"
                     "run             {}\nunfix           damp\n",
                     stage_steps, ramp.hold_time,
                     std::max<long long>(1, std::llround(ramp.hold_time / dv.time_step)));
    s += fmt::format("# settling at the new stiffness with the production friction, undamped "
                     "({} s)\n",
                     def.settle_time);
    s += settle_report(def) + "write_restart   settled.restart\n";
    return s;
}

namespace {

std::string block_atoms(const Scene3dDefinition& def, const BlockSpheres& b, const Types& t) {
    const double xc = 0.5 * def.cushion_width;
    std::string s =
        fmt::format("# the block: {} spheres on its surface of revolution, lowest point at z = 0\n",
                    b.spheres.size());
    for (const SpherePosition& p : b.spheres)
        s += fmt::format("create_atoms    {} single {} {} {} units box\n", t.block, xc + p.x,
                         xc + p.y, p.z);
    s += fmt::format("group           block type {}\nset             group block diameter {}\n"
                     "set             group block density {}\n",
                     t.block, b.diameter, b.density);
    // Lift: the lowest point `gap` above the highest grain top under the block.
    const double R = def.block.profile.max_radius();
    s += fmt::format(
        "region          foot cylinder z {0} {0} {1} INF INF units box\n"
        "group           foot region foot\ngroup           footsand intersect sand foot\n"
        "variable        lift equal bound(footsand,zmax)+{2}+{3}\n"
        "displace_atoms  block move 0 0 ${{lift}} units box\n"
        "velocity        block set 0 0 {4} units box\n",
        xc, R + def.d_max, 0.5 * def.d_max, def.block.gap, -def.block.velocity);
    return s;
}

/// The energy guard's floor [m]: the base spheres' centres less 2 d_max (2D: the lowest
/// fixed body less 2 largest diameters, dem::PhysicsGuard).
double guard_floor(const Scene3dDefinition& def) {
    return -0.5 * derive(def).base_spacing - 2.0 * def.d_max;
}

std::string probes(const Scene3dDefinition& def, const Scene3dDerived& dv, const BlockSpheres& b) {
    const int n = dv.steps_per_sample;
    const double xc = 0.5 * def.cushion_width;
    std::string s = fmt::format(
        "# probes (docs/lammps-3d.md \"Output files\"): contact forces on the block (its weight\n"
        "# added back), on the base and on the walls; the block's lowest point and velocity\n"
        "compute         fzblock block reduce sum fz\ncompute         fzbase base reduce sum fz\n"
        "compute         fzwall walls reduce sum fz\n"
        "variable        t equal step*dt\nvariable        st equal step\n"
        "variable        Ff equal c_fzblock+mass(block)*{0}\nvariable        Ft equal -c_fzbase\n"
        "variable        Fw equal -c_fzwall\nvariable        zlow equal xcm(block,z)-{1}\n"
        "variable        vdown equal -vcm(block,z)\n"
        "fix             fstep all ave/time 1 1 1 v_t v_Ff v_Ft v_zlow file forces_step.txt format "
        "\" %.10g\"\n"
        "fix             fmean all ave/time 1 {2} {2} v_Ff v_Ft v_Fw\n"
        "variable        Ffm equal f_fmean[1]\nvariable        Ftm equal f_fmean[2]\n"
        "variable        Fwm equal f_fmean[3]\n"
        "fix             samples all print {2} \"${{st}} ${{t}} ${{Ffm}} ${{Ftm}} ${{Fwm}} "
        "${{zlow}} ${{vdown}}\" "
        "file samples.txt screen no title \"# step time_s F_block_N F_base_N F_walls_N z_low_m "
        "v_down_m_s\"\n",
        standard_gravity, b.centroid_height, n);
    s += fmt::format(
        "# the base force in {0} rings of width {1} m about the impact axis, out to the corner\n"
        "compute         rings base chunk/atom bin/cylinder z lower {2} {3} {3} 0 {4} {0} discard "
        "yes units box\n"
        "variable        fdown atom -fz\ncompute         ringF base reduce/chunk rings sum "
        "v_fdown\n"
        "compute         ringN base property/chunk rings count\n"
        "fix             rings all ave/time 1 {5} {5} c_ringF c_ringN mode vector file rings.txt "
        "format \" %.10g\"\n",
        def.rings, dv.ring_width, 4.0 * dv.box_top, xc, dv.ring_outer_radius, n);
    // compute pair/local manual page: `cutoff radius` keeps the pairs closer than the sum
    // of their radii (those in contact); reduce min of none gives 1e20.
    s += fmt::format(
        "# the physics guards (docs/lammps-3d.md \"Physics guards\"): the smallest centre\n"
        "# distance of two spheres in contact (all, and two grains), and the kinetic energy of\n"
        "# the moving bodies plus their potential energy above z = {0} m (the base's centres\n"
        "# less 2 d_max)\n"
        "compute         pdist all pair/local dist cutoff radius\n"
        "compute         dmin all reduce min c_pdist\n"
        "compute         gdist sand pair/local dist cutoff radius\n"
        "compute         gmin sand reduce min c_gdist\n"
        "variable        epot atom mass*{1}*(z-({0}))\n"
        "compute         epot mobile reduce sum v_epot\ncompute         ekin mobile ke\n"
        "variable        dmin equal c_dmin\nvariable        gmin equal c_gmin\n"
        "variable        energy equal c_ekin+c_epot\n"
        "# and the block's axis in x and y (its centre of mass, unwrapped across periodic sides)\n"
        "variable        bx equal xcm(block,x)\nvariable        by equal xcm(block,y)\n"
        "fix             guards all print {2} \"${{st}} ${{t}} ${{dmin}} ${{gmin}} ${{energy}} "
        "${{bx}} ${{by}}\" file {3} screen no title \"# step time_s min_contact_distance_m "
        "min_grain_distance_m energy_J block_x_m block_y_m\"\n",
        guard_floor(def), standard_gravity, n, scene3d_guards_file);
    return s;
}

} // namespace

std::string impact_script(const Scene3dDefinition& def) {
    const Scene3dDerived dv = derive(def);
    const BlockSpheres b = build_block_spheres(def.block);
    const Types t(def.size_classes);
    std::string s = header(def, dv, "impact") +
                    "processors      * * 1\nread_restart    settled.restart\nreset_timestep  0\n"
                    "comm_modify     vel yes\n";
    // run 0 hands the restart's contact histories to the pair style; only then may atoms
    // be created (create_atoms refuses while per-atom restart data is pending).
    s += pair_coeff(def, dv, def.friction) + neighbours(def, dv, true) +
         "run             0 post no\n";
    s += block_atoms(def, b, t) + "neigh_modify    exclude group block block\n";
    s += fmt::format(
        "group           mobile union sand block\ntimestep        {}\n"
        "fix             grav mobile gravity {} vector 0 0 -1\n"
        "fix             move sand nve/sphere\nfix             body block rigid single\n"
        "# fix rigid takes 6 degrees of freedom from each (finite-size) block sphere, the\n"
        "# thermo temperature counts 3: give back 3 each (only the printed temperature)\n"
        "compute_modify  thermo_temp extra/dof {}\n",
        dv.time_step, standard_gravity, -3.0 * static_cast<double>(b.spheres.size()));
    s += probes(def, dv, b);
    s += fmt::format(
        "thermo_style    custom step time atoms ke v_Ff v_Ft v_zlow v_vdown\nthermo          {}\n",
        10 * dv.steps_per_sample);
    if (def.ignore_lost_grains) // thermo_modify manual page: lost ignore drops them
        s += "thermo_modify   lost ignore\n";
    s += fmt::format(
        "run             {}\n"
        "print           \"rockshed-lammps3d-complete {}\" file complete.txt screen no\n",
        dv.impact_steps, dv.impact_steps);
    if (def.ignore_lost_grains)
        s += "print           \"sand_spheres_end $(count(sand))\" file impact_end.txt screen no\n";
    return s;
}

std::string run_readme(const Scene3dDefinition& def) {
    const Scene3dDerived dv = derive(def);
    return fmt::format(
        "rockshed 3D scene for LAMMPS (docs/lammps-3d.md)\n\n"
        "Needs: LAMMPS with the GRANULAR and RIGID packages (tested: Debian 12 package lammps\n"
        "20220106, which reports 29 Sep 2021 - Update 2) and MPI. Units: si (m, kg, s, N).\n\n"
        "Run: sh run.sh (N=4 sh run.sh for 4 MPI ranks). pour.in pours {} spheres, trims the\n"
        "cushion at T = {} m and settles it (settled.restart, settle_report.txt); impact.in\n"
        "drops the block (M = {} kg, v0 = {} m/s) and writes, every {} s ({} steps of {} s):\n\n"
        "samples.txt      # comment line, then: step time_s F_block_N F_base_N F_walls_N z_low_m "
        "v_down_m_s\n"
        "                 forces: means over the interval ending at time_s; F_block the upward\n"
        "                 contact force on the block, F_base / F_walls the downward contact force\n"
        "                 on the base / walls; z_low the block's lowest point, v_down its\n"
        "                 downward velocity (both at time_s). time_s counts from the release.\n"
        "rings.txt        per sample: a line 'step {}', then {} lines 'ring F_N count': the\n"
        "                 downward force on the base spheres whose centre is at a distance in\n"
        "                 [(ring-1) dr, ring dr] of the impact axis (dr = {} m; the last ring "
        "reaches\n"
        "                 the base's corner), interval mean, and how many spheres the ring holds.\n"
        "forces_step.txt  every step: step time_s F_block_N F_base_N z_low_m (instantaneous).\n"
        "settle_report.txt  key value lines: the settled cushion (spheres, mass, static base "
        "force,\n"
        "                 fastest grain, surface, dry density and void ratio in an interior "
        "window).\n"
        "complete.txt     written when the impact run has finished; without it the run is "
        "incomplete.\n",
        dv.grains_poured, def.thickness, def.block.mass, def.block.velocity, def.output_interval,
        dv.steps_per_sample, dv.time_step, def.rings, def.rings, dv.ring_width);
}

std::string run_shell(const Scene3dDefinition& def) {
    (void)derive(def);
    return "#!/bin/sh\n"
           "# rockshed 3D scene: pour and settle, then the impact (README.txt). N ranks: N=4 sh "
           "run.sh\n"
           "# MPIRUN_FLAGS passes options to mpirun (e.g. --oversubscribe, --allow-run-as-root).\n"
           "set -e\ncd \"$(dirname \"$0\")\"\nrm -f complete.txt\n"
           "mpirun -np ${N:-1} ${MPIRUN_FLAGS:-} lmp -in pour.in -log pour.log\n"
           "mpirun -np ${N:-1} ${MPIRUN_FLAGS:-} lmp -in impact.in -log impact.log\n";
}

std::vector<RunFile> run_folder(const Scene3dDefinition& def) {
    def.validate();
    return {{"pour.in", pour_script(def)},
            {"impact.in", impact_script(def)},
            {"README.txt", run_readme(def)},
            {"run.sh", run_shell(def)}};
}

} // namespace rockshed::lammps
