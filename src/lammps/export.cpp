// The block scene as a LAMMPS run folder (docs/dem.md "LAMMPS engine"). Every LAMMPS
// command used is from the LAMMPS manual of the 29 Sep 2021 release (the Debian 12
// package `lammps`); the command's manual page is named where it is written.
#include "rockshed/lammps/export.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/dem/body.hpp"
#include "rockshed/dem/contact_law.hpp"
#include "rockshed/dem/scene_record.hpp"
#include "run_folder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rockshed::lammps {

namespace {

constexpr int boundary_type = 1;
constexpr int block_type = 2;
constexpr int first_clump_type = 3;

// One rigid body of the folder: molecule ID, mass properties, velocity.
struct RigidBody {
    long long molecule = 0;
    dem::MassProperties mass;
    double vx = 0.0, vy = 0.0, omega = 0.0;
};

// The atoms, the rigid bodies and the type of each clump.
struct Scene {
    std::string atoms, molecules;   // data file sections
    std::vector<RigidBody> bodies;  // clumps, then the block
    std::vector<double> class_mass; // representative mass of each clump class [kg]
    double block_mass = 0.0;
    double block_extent = 0.0; // the block's reach from its owning atom [m] (body_extent)
    double x_min = 1e300, x_max = -1e300, y_min = 1e300, y_max = -1e300;
    long long base_first = 0, base_last = 0, wall_first = 0, wall_last = 0;
    ExportInfo info;
};

// The clumps' mass classes: [m_min, m_max] cut into `n` classes of equal mass ratio,
// each represented by the geometric mean of its bounds.
struct MassClasses {
    double m_min = 0.0, ratio = 1.0;
    int n = 1;
    int of(double m) const {
        if (n == 1 || ratio <= 1.0)
            return 0;
        const double u = std::log(m / m_min) / std::log(ratio);
        return std::clamp(static_cast<int>(std::floor(u)), 0, n - 1);
    }
    double representative(int k) const { return m_min * std::pow(ratio, k + 0.5); }
};

MassClasses mass_classes(const dem::Packing& packing, int n) {
    double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
    for (const dem::BodyDef& b : packing.bodies)
        if (b.motion == dem::Motion::Free) {
            const double m = dem::mass_properties(b.discs, b.density).mass;
            lo = std::min(lo, m), hi = std::max(hi, m);
        }
    if (!(hi > 0.0))
        throw ParameterError("packing", "the packing has no clumps");
    MassClasses c;
    c.m_min = lo;
    c.n = n;
    c.ratio = hi > lo ? std::pow(hi / lo * (1.0 + 1e-12), 1.0 / n) : 1.0;
    return c;
}

void add_disc(Scene& s, long long id, int type, const dem::DiscDef& d, double density,
              long long molecule, long long bin) {
    // Atoms section of atom_style sphere: atom-ID atom-type diameter density x y z
    // (read_data manual); the mass is set by `set ... density/disc` in the script.
    s.atoms += fmt::format("{} {} {} {} {} {} 0\n", id, type, 2.0 * d.radius, density, d.x, d.y);
    s.molecules += fmt::format("{} {} {}\n", id, molecule, bin);
    s.x_min = std::min(s.x_min, d.x - d.radius), s.x_max = std::max(s.x_max, d.x + d.radius);
    s.y_min = std::min(s.y_min, d.y - d.radius), s.y_max = std::max(s.y_max, d.y + d.radius);
}

// A bound on how far a body reaches from the atom LAMMPS makes its owner, one near its
// centre (manual: fix rigid/small, "the ghost cutoff must exceed the body extent"): for
// the centre of mass and the unweighted centre, the farthest rim from the centre plus the
// nearest disc's distance to it plus the largest radius (triangle inequality) [m].
double body_extent(const std::vector<dem::DiscDef>& discs, const dem::MassProperties& m) {
    const double n = static_cast<double>(discs.size());
    double gx = 0.0, gy = 0.0, r_max = 0.0;
    for (const dem::DiscDef& d : discs)
        gx += d.x / n, gy += d.y / n, r_max = std::max(r_max, d.radius);
    double extent = 0.0;
    for (const auto& [cx, cy] : {std::pair{m.cx, m.cy}, std::pair{gx, gy}}) {
        double rim = 0.0, nearest = std::numeric_limits<double>::infinity();
        for (const dem::DiscDef& d : discs) {
            const double r = std::hypot(d.x - cx, d.y - cy);
            rim = std::max(rim, r + d.radius), nearest = std::min(nearest, r);
        }
        extent = std::max(extent, rim + nearest + r_max);
    }
    return extent;
}

RigidBody rigid_body(const dem::BodyDef& b, long long molecule) {
    return {molecule, dem::mass_properties(b.discs, b.density), b.vx, b.vy, b.omega};
}

// Boundary atoms first (base, then walls, in the packing's order), then the clumps,
// then the block: molecule 0 for the boundary, 1..N the clumps, N+1 the block.
Scene build_scene(const dem::SceneSetup& setup, const dem::Packing& packing,
                  const ExportSettings& es) {
    Scene s;
    const MassClasses classes = mass_classes(packing, es.mass_classes);
    for (int k = 0; k < classes.n; ++k)
        s.class_mass.push_back(classes.representative(k));
    long long id = 0;
    s.base_first = id + 1;
    for (std::size_t k = 0; k < setup.base.size(); ++k) {
        const dem::BodyDef& b = packing.bodies[setup.base[k]];
        for (const dem::DiscDef& d : b.discs)
            add_disc(s, ++id, boundary_type, d, b.density, 0, setup.base_bin[k] + 1);
    }
    s.base_last = id;
    s.wall_first = id + 1;
    for (std::uint32_t w : setup.walls)
        for (const dem::DiscDef& d : packing.bodies[w].discs)
            add_disc(s, ++id, boundary_type, d, packing.bodies[w].density, 0, 0);
    s.wall_last = id;
    s.info.boundary_atoms = static_cast<std::size_t>(id);
    long long molecule = 0;
    for (const dem::BodyDef& b : packing.bodies) {
        if (b.motion != dem::Motion::Free)
            continue;
        s.bodies.push_back(rigid_body(b, ++molecule));
        const double m = s.bodies.back().mass.mass;
        const int cls = classes.of(m);
        s.info.cushion_mass += m;
        s.info.max_dashpot_error =
            std::max(s.info.max_dashpot_error, std::abs(std::sqrt(s.class_mass[cls] / m) - 1.0));
        for (const dem::DiscDef& d : b.discs)
            add_disc(s, ++id, first_clump_type + cls, d, b.density, molecule, 0);
    }
    s.info.clumps = s.bodies.size();
    s.info.sand_atoms = static_cast<std::size_t>(id) - s.info.boundary_atoms;
    s.bodies.push_back(rigid_body(setup.block, ++molecule));
    const RigidBody& block = s.bodies.back();
    for (const dem::DiscDef& d : setup.block.discs)
        add_disc(s, ++id, block_type, d, setup.block.density, molecule, 0);
    s.block_extent = body_extent(setup.block.discs, block.mass);
    s.block_mass = block.mass.mass;
    s.info.block_mass = s.block_mass;
    s.info.block_atoms = setup.block.discs.size();
    s.info.atoms = static_cast<std::size_t>(id);
    s.info.atom_types = first_clump_type - 1 + classes.n;
    return s;
}

std::string data_text(const Scene& s, double margin) {
    // Header and sections of read_data (manual: read_data), the Molecules section read
    // into `fix property/atom mol i_bin` (manual: fix property/atom, read_data fix keyword).
    std::string t = "rockshed block scene (LAMMPS data file, atom_style sphere, units si)\n\n";
    t += fmt::format("{} atoms\n{} atom types\n\n", s.info.atoms, s.info.atom_types);
    t += fmt::format("{} {} xlo xhi\n{} {} ylo yhi\n-0.5 0.5 zlo zhi\n\n", s.x_min - margin,
                     s.x_max + margin, s.y_min - margin, s.y_max + margin);
    t += "Atoms # sphere\n\n" + s.atoms + "\nMolecules\n\n" + s.molecules;
    return t;
}

std::string bodies_text(const std::vector<RigidBody>& bodies) {
    // fix rigid/small infile (manual: fix rigid, "infile"): one line per body, ID masstotal
    // xcm ycm zcm ixx iyy izz ixy ixz iyz vxcm vycm vzcm lx ly lz ixcm iycm izcm. In 2D
    // only izz acts (the embedded DEM's I: discs m r²/2 plus parallel axes); ixx = iyy =
    // izz/2 are the thin plate's. l = I ω is the angular momentum.
    std::string t = "# rigid bodies of the rockshed scene\n";
    t += fmt::format("{}\n", bodies.size());
    for (const RigidBody& b : bodies) {
        const double I = b.mass.inertia;
        t += fmt::format("{} {} {} {} 0 {} {} {} 0 0 0 {} {} 0 0 0 {} 0 0 0\n", b.molecule,
                         b.mass.mass, b.mass.cx, b.mass.cy, 0.5 * I, 0.5 * I, I, b.vx, b.vy,
                         I * b.omega);
    }
    return t;
}

} // namespace

double export_end_time(const dem::SceneParams& p, const ExportSettings& es,
                       double end_penetration) {
    if (es.end_time > 0.0)
        return es.end_time;
    const double cap = p.duration > 0.0 ? p.duration : p.max_duration;
    if (p.mode != dem::LoadingMode::ConstantVelocity)
        return cap;
    return std::min(cap, (p.gap + end_penetration) / p.velocity + 2.0 * p.output_interval);
}

ExportedRun export_run(const dem::SceneParams& p, const core::BlockProfile& envelope,
                       const dem::Packing& packing, const dem::WorldSettings& ws,
                       const ExportSettings& es) {
    if (es.mass_classes < 1 || es.mass_classes > 200)
        throw ParameterError("mass_classes", "must be in [1, 200]");
    if (!(es.settle_time >= 0.0) || !std::isfinite(es.settle_time))
        throw ParameterError("settle_time", "must be >= 0 s");
    if (!(es.settle_damping >= 0.0) || !std::isfinite(es.settle_damping))
        throw ParameterError("settle_damping", "must be >= 0 kg/s");
    if (es.thermo_intervals < 1)
        throw ParameterError("thermo_intervals", "must be >= 1");
    const dem::SceneSetup setup = dem::setup_scene(p, envelope, packing, ws);
    const Scene s = build_scene(setup, packing, es);
    ScriptInputs in;
    in.params = &p;
    in.world = &ws;
    in.setup = &setup;
    in.class_mass = s.class_mass;
    in.block_mass = s.block_mass;
    in.block_extent = s.block_extent;
    in.cushion_mass = s.info.cushion_mass;
    in.sand_density = packing.params.density;
    in.base_first = s.base_first, in.base_last = s.base_last;
    in.wall_first = s.wall_first, in.wall_last = s.wall_last;
    in.sand_types_last = s.info.atom_types;
    in.end_time = export_end_time(p, es, setup.end_penetration);
    in.thermo_intervals = es.thermo_intervals;
    in.floor = guard_box(packing, setup.block).floor();
    ExportedRun out;
    out.info = s.info;
    out.info.end_time = in.end_time;
    out.info.steps = std::llround(in.end_time / ws.time_step);
    in.steps = out.info.steps;
    out.info.settle_steps = std::llround(es.settle_time / ws.time_step);
    in.settle_steps = out.info.settle_steps;
    in.settle_damping = es.settle_damping;
    out.files.push_back({input_script, script_text(in)});
    out.files.push_back({data_file, data_text(s, 0.1)});
    out.files.push_back({bodies_file, bodies_text({s.bodies.begin(), s.bodies.end() - 1})});
    out.files.push_back({block_file, bodies_text({s.bodies.back()})});
    out.files.push_back({packing_file, dem::packing_to_text(packing)});
    out.files.push_back({manifest_file, manifest_text(in, packing, out.info)});
    out.files.push_back({"run.sh", run_script_text()});
    out.files.push_back({"README.md", readme_text(in, out.info)});
    return out;
}

} // namespace rockshed::lammps
