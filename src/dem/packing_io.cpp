// The packing file (docs/dem.md "Packing file") and the packing cache.
#include "rockshed/dem/packing.hpp"

#include "rockshed/core/error.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include <unistd.h>

namespace rockshed::dem {

namespace {

constexpr const char* magic = "rockshed-dem-packing";
constexpr int format_version = 1;
// Bumped whenever the generator or the engine changes what a packing comes out as, so
// that a cache never serves a packing of an older engine (part of the key).
constexpr int generator_version = 3;

// Shortest text that reads back to the same double (std::to_chars round trip).
std::string exact(double x) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, r.ptr);
}

const char* motion_name(Motion m) {
    switch (m) {
    case Motion::Free: return "free";
    case Motion::Fixed: return "fixed";
    case Motion::Kinematic: return "kinematic";
    }
    return "free";
}

const char* no_tension_name(NoTension n) {
    return n == NoTension::TotalForce ? "total_force" : "spring_only";
}

struct Reader {
    std::istream& in;
    std::string path;
    int line_no = 0;
    std::istringstream line;

    [[noreturn]] void fail(const std::string& what) const {
        throw ComputationError(path + ":" + std::to_string(line_no) + ": packing file: " + what);
    }
    // Next line, which must start with `word`.
    void expect(const std::string& word) {
        std::string text;
        if (!std::getline(in, text)) fail("unexpected end of file, expected '" + word + "'");
        ++line_no;
        line = std::istringstream(text);
        std::string w;
        line >> w;
        if (w != word) fail("expected '" + word + "', found '" + w + "'");
    }
    std::string word() {
        std::string w;
        if (!(line >> w)) fail("missing field");
        return w;
    }
    double number() {
        const std::string w = word();
        double x = 0.0;
        const auto r = std::from_chars(w.data(), w.data() + w.size(), x);
        if (r.ec != std::errc() || r.ptr != w.data() + w.size()) fail("not a number: '" + w + "'");
        return x;
    }
    unsigned long long count() {
        const std::string w = word();
        unsigned long long n = 0;
        const auto r = std::from_chars(w.data(), w.data() + w.size(), n);
        if (r.ec != std::errc() || r.ptr != w.data() + w.size()) fail("not a count: '" + w + "'");
        return n;
    }
};

} // namespace

std::string packing_key_text(const PackingParams& p) {
    std::ostringstream o;
    const ContactMaterial& m = p.material;
    o << "format " << format_version << "\n"
      << "generator " << generator_version << "\n"
      << "width " << exact(p.width) << "\nthickness " << exact(p.thickness) << "\n"
      << "d_min " << exact(p.d_min) << "\nd_max " << exact(p.d_max) << "\n"
      << "density " << exact(p.density) << "\n"
      << "normal_stiffness " << exact(m.normal_stiffness) << "\n"
      << "shear_stiffness " << exact(m.shear_stiffness) << "\n"
      << "normal_damping_ratio " << exact(m.normal_damping_ratio) << "\n"
      << "shear_damping_ratio " << exact(m.shear_damping_ratio) << "\n"
      << "friction_coefficient " << exact(m.friction_coefficient) << "\n"
      << "no_tension " << no_tension_name(m.no_tension) << "\n"
      << "deposition_friction_coefficient " << exact(p.deposition_friction_coefficient) << "\n"
      << "boundary_disc_diameter " << exact(p.boundary_disc_diameter) << "\n"
      << "time_step " << exact(p.time_step) << "\n"
      << "target_void_ratio " << exact(p.target_void_ratio) << "\n"
      << "calibrate_deposition_friction " << (p.calibrate_deposition_friction ? 1 : 0) << "\n"
      << "void_ratio_tolerance " << exact(p.void_ratio_tolerance) << "\n"
      << "max_calibration_runs " << p.max_calibration_runs << "\n"
      << "fill_factor " << exact(p.fill_factor) << "\n"
      << "rest_speed " << exact(p.rest_speed) << "\n"
      << "deposition_rest_speed " << exact(p.deposition_rest_speed) << "\n"
      << "max_deposition_time " << exact(p.max_deposition_time) << "\n"
      << "max_settle_time " << exact(p.max_settle_time) << "\n"
      << "interior_margin " << exact(p.interior_margin) << "\n"
      << "seed " << p.seed << "\n";
    return o.str();
}

std::string packing_key(const PackingParams& p) {
    std::uint64_t h = 1469598103934665603ull; // FNV-1a 64
    for (unsigned char c : packing_key_text(p)) {
        h ^= c;
        h *= 1099511628211ull;
    }
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

void save_packing(const Packing& pk, const std::string& path) {
    std::ostringstream o;
    o << magic << " " << format_version << "\n";
    o << "key " << packing_key(pk.params) << "\n";
    std::istringstream params(packing_key_text(pk.params));
    for (std::string l; std::getline(params, l);) o << "param " << l << "\n";
    const PackingReport& r = pk.report;
    o << "report deposition_time " << exact(r.deposition_time) << "\n"
      << "report settle_time " << exact(r.settle_time) << "\n"
      << "report deposition_at_rest " << (r.deposition_at_rest ? 1 : 0) << "\n"
      << "report settled_at_rest " << (r.settled_at_rest ? 1 : 0) << "\n"
      << "report max_speed " << exact(r.max_speed) << "\n"
      << "report max_overlap_ratio " << exact(r.max_overlap_ratio) << "\n"
      << "report runtime_s " << exact(r.runtime_s) << "\n"
      << "report deposition_friction_used " << exact(r.deposition_friction_used) << "\n"
      << "report calibration_runs " << r.calibration_runs << "\n";
    o << "bodies " << pk.bodies.size() << "\n";
    for (const PackedBody& b : pk.bodies) {
        o << "body " << motion_name(b.motion) << " " << b.discs.size() << " " << exact(b.vx) << " "
          << exact(b.vy) << " " << exact(b.omega) << "\n";
        for (const DiscDef& d : b.discs)
            o << "disc " << exact(d.x) << " " << exact(d.y) << " " << exact(d.radius) << "\n";
    }
    o << "contacts " << pk.contacts.size() << "\n";
    for (const PackedContact& c : pk.contacts)
        o << "contact " << c.disc_i << " " << c.disc_j << " " << exact(c.nx) << " " << exact(c.ny)
          << " " << exact(c.shear_spring_force) << "\n";
    o << "end\n";
    // Whole or nothing: write a temporary file beside the target, then rename.
    // The process id keeps two runs filling the same cache entry apart.
    const std::string tmp = path + ".tmp" + std::to_string(static_cast<long>(::getpid()));
    {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        if (!f) throw ComputationError("cannot write packing file " + tmp);
        const std::string s = o.str();
        f.write(s.data(), static_cast<std::streamsize>(s.size()));
        f.flush();
        if (!f) throw ComputationError("cannot write packing file " + tmp);
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::filesystem::remove(tmp, ec);
        throw ComputationError("cannot write packing file " + path);
    }
}

Packing load_packing(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw ComputationError("cannot read packing file " + path);
    Reader rd{f, path, 0, {}};
    rd.expect(magic);
    if (rd.count() != static_cast<unsigned long long>(format_version))
        rd.fail("unsupported format version");
    Packing pk;
    rd.expect("key");
    const std::string key = rd.word();
    // Parameters: read back by name.
    PackingParams& p = pk.params;
    std::string key_text;
    const std::string defaults = packing_key_text(PackingParams{});
    const auto param_lines = std::count(defaults.begin(), defaults.end(), '\n');
    for (long k = 0; k < param_lines; ++k) {
        rd.expect("param");
        const std::string name = rd.word();
        const std::string value = rd.word();
        key_text += name + " " + value + "\n";
        std::istringstream v(value);
        const auto d = [&]() {
            double x = 0.0;
            const auto r = std::from_chars(value.data(), value.data() + value.size(), x);
            if (r.ec != std::errc()) rd.fail("bad value of " + name);
            return x;
        };
        if (name == "format" || name == "generator") continue; // checked through the key text
        else if (name == "width") p.width = d();
        else if (name == "thickness") p.thickness = d();
        else if (name == "d_min") p.d_min = d();
        else if (name == "d_max") p.d_max = d();
        else if (name == "density") p.density = d();
        else if (name == "normal_stiffness") p.material.normal_stiffness = d();
        else if (name == "shear_stiffness") p.material.shear_stiffness = d();
        else if (name == "normal_damping_ratio") p.material.normal_damping_ratio = d();
        else if (name == "shear_damping_ratio") p.material.shear_damping_ratio = d();
        else if (name == "friction_coefficient") p.material.friction_coefficient = d();
        else if (name == "no_tension")
            p.material.no_tension = value == "spring_only" ? NoTension::SpringOnly : NoTension::TotalForce;
        else if (name == "deposition_friction_coefficient") p.deposition_friction_coefficient = d();
        else if (name == "boundary_disc_diameter") p.boundary_disc_diameter = d();
        else if (name == "time_step") p.time_step = d();
        else if (name == "target_void_ratio") p.target_void_ratio = d();
        else if (name == "calibrate_deposition_friction") p.calibrate_deposition_friction = d() != 0.0;
        else if (name == "void_ratio_tolerance") p.void_ratio_tolerance = d();
        else if (name == "max_calibration_runs") p.max_calibration_runs = static_cast<int>(d());
        else if (name == "fill_factor") p.fill_factor = d();
        else if (name == "rest_speed") p.rest_speed = d();
        else if (name == "deposition_rest_speed") p.deposition_rest_speed = d();
        else if (name == "max_deposition_time") p.max_deposition_time = d();
        else if (name == "max_settle_time") p.max_settle_time = d();
        else if (name == "interior_margin") p.interior_margin = d();
        else if (name == "seed") {
            const auto r = std::from_chars(value.data(), value.data() + value.size(), p.seed);
            if (r.ec != std::errc()) rd.fail("bad seed");
        } else rd.fail("unknown parameter '" + name + "'");
    }
    if (key_text != packing_key_text(p) || key != packing_key(p))
        rd.fail("parameters do not match the key (edited or from another version)");
    PackingReport& r = pk.report;
    const auto report = [&](const char* name) {
        rd.expect("report");
        if (rd.word() != name) rd.fail(std::string("expected report ") + name);
        return rd.number();
    };
    r.deposition_time = report("deposition_time");
    r.settle_time = report("settle_time");
    r.deposition_at_rest = report("deposition_at_rest") != 0.0;
    r.settled_at_rest = report("settled_at_rest") != 0.0;
    r.max_speed = report("max_speed");
    r.max_overlap_ratio = report("max_overlap_ratio");
    r.runtime_s = report("runtime_s");
    r.deposition_friction_used = report("deposition_friction_used");
    r.calibration_runs = static_cast<int>(report("calibration_runs"));
    rd.expect("bodies");
    const auto nb = rd.count();
    std::size_t discs = 0;
    pk.bodies.reserve(nb);
    for (unsigned long long b = 0; b < nb; ++b) {
        rd.expect("body");
        PackedBody pb;
        const std::string m = rd.word();
        if (m == "free") pb.motion = Motion::Free;
        else if (m == "fixed") pb.motion = Motion::Fixed;
        else if (m == "kinematic") pb.motion = Motion::Kinematic;
        else rd.fail("unknown motion '" + m + "'");
        const auto nd = rd.count();
        pb.vx = rd.number(), pb.vy = rd.number(), pb.omega = rd.number();
        for (unsigned long long k = 0; k < nd; ++k) {
            rd.expect("disc");
            DiscDef d;
            d.x = rd.number(), d.y = rd.number(), d.radius = rd.number();
            if (!(d.radius > 0.0)) rd.fail("disc radius must be > 0");
            pb.discs.push_back(d);
        }
        discs += pb.discs.size();
        pk.bodies.push_back(std::move(pb));
    }
    rd.expect("contacts");
    const auto nc = rd.count();
    for (unsigned long long k = 0; k < nc; ++k) {
        rd.expect("contact");
        PackedContact c;
        const auto i = rd.count(), j = rd.count();
        if (i >= discs || j >= discs || i >= j) rd.fail("bad disc indices of a contact");
        c.disc_i = static_cast<std::uint32_t>(i);
        c.disc_j = static_cast<std::uint32_t>(j);
        c.nx = rd.number(), c.ny = rd.number(), c.shear_spring_force = rd.number();
        pk.contacts.push_back(c);
    }
    rd.expect("end");
    // The measures follow from the bodies: recompute them.
    WorldSettings ws;
    ws.time_step = p.time_step;
    const World w = make_world(pk, ws);
    measure_packing(w, p, r);
    r.target_reached = std::abs(r.interior.void_ratio - p.target_void_ratio) <= p.void_ratio_tolerance;
    return pk;
}

CachedPacking load_or_generate_packing(const PackingParams& params, const std::string& cache_dir,
                                       const ProgressCallback& progress) {
    CachedPacking out;
    if (cache_dir.empty()) {
        out.packing = generate_packing(params, progress);
        return out;
    }
    validate(params);
    out.path = (std::filesystem::path(cache_dir) / ("dem-packing-" + packing_key(params) + ".txt")).string();
    if (std::filesystem::exists(out.path)) {
        try {
            Packing pk = load_packing(out.path);
            if (packing_key_text(pk.params) == packing_key_text(params)) {
                out.packing = std::move(pk);
                out.from_cache = true;
                return out;
            }
        } catch (const ComputationError&) {
            // An unreadable cache entry (truncated, older format) is regenerated and
            // overwritten: the cache is never the only copy of anything.
        }
    }
    out.packing = generate_packing(params, progress);
    std::error_code ec;
    std::filesystem::create_directories(cache_dir, ec);
    if (ec) throw ComputationError("cannot create the packing cache directory " + cache_dir + ": " + ec.message());
    save_packing(out.packing, out.path);
    return out;
}

} // namespace rockshed::dem
