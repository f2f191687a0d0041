// The packing as text (docs/dem.md "Packing file") and the key of its parameters.
// Bytes in, bytes out: files and the cache are the files library's (files/packing_cache.hpp).
#include "rockshed/dem/packing.hpp"
#include "rockshed/dem/packing_fields.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/core/hash.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <system_error>

namespace rockshed::dem {

namespace {

constexpr const char* magic = "rockshed-dem-packing";
// Version 2: each body line carries its boundary role. Part of the key, so a cache
// never serves a file of another version; a file of another version is refused.
constexpr int format_version = 2;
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
    case Motion::Free:
        return "free";
    case Motion::Fixed:
        return "fixed";
    case Motion::Kinematic:
        return "kinematic";
    }
    return "free";
}

const char* role_name(BoundaryRole r) {
    switch (r) {
    case BoundaryRole::None:
        return "none";
    case BoundaryRole::Base:
        return "base";
    case BoundaryRole::LeftWall:
        return "left_wall";
    case BoundaryRole::RightWall:
        return "right_wall";
    }
    return "none";
}

const char* no_tension_name(NoTension n) {
    return n == NoTension::TotalForce ? "total_force" : "spring_only";
}

// Reads the text line by line, each line as words separated by blanks; every error
// names the source and the line.
class LineReader {
  public:
    LineReader(std::string_view text, std::string source)
        : text_(text), source_(std::move(source)) {}

    [[noreturn]] void fail(const std::string& what) const {
        throw ComputationError(source_ + ":" + std::to_string(line_no_) +
                               ": packing file: " + what);
    }
    // Next line, which must start with `word`.
    void expect(const std::string& word) {
        if (pos_ >= text_.size())
            fail("unexpected end of file, expected '" + word + "'");
        const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
        line_ = text_.substr(pos_, end - pos_);
        pos_ = end + 1;
        ++line_no_;
        const std::string_view w = next_word();
        if (w != word)
            fail("expected '" + word + "', found '" + std::string(w) + "'");
    }
    std::string word() {
        const std::string_view w = next_word();
        if (w.empty())
            fail("missing field");
        return std::string(w);
    }
    double number() { return to_number(word()); }
    double to_number(const std::string& w) const {
        double x = 0.0;
        const auto r = std::from_chars(w.data(), w.data() + w.size(), x);
        if (r.ec != std::errc() || r.ptr != w.data() + w.size())
            fail("not a number: '" + w + "'");
        return x;
    }
    unsigned long long count() {
        const std::string w = word();
        unsigned long long n = 0;
        const auto r = std::from_chars(w.data(), w.data() + w.size(), n);
        if (r.ec != std::errc() || r.ptr != w.data() + w.size())
            fail("not a count: '" + w + "'");
        return n;
    }

  private:
    std::string_view next_word() {
        constexpr std::string_view blanks = " \t\r\v\f";
        const std::size_t first = std::min(line_.find_first_not_of(blanks), line_.size());
        const std::size_t last = std::min(line_.find_first_of(blanks, first), line_.size());
        const std::string_view w = line_.substr(first, last - first);
        line_.remove_prefix(last);
        return w;
    }

    std::string_view text_;
    std::string source_;
    std::size_t pos_ = 0;
    int line_no_ = 0;
    std::string_view line_; // the rest of the current line
};

// One `param <name> <value>` line into the parameters (the field table,
// dem/packing_fields.hpp); false for an unknown name.
bool set_param(PackingParams& p, const std::string& name, const std::string& value,
               const LineReader& rd) {
    if (name == "format" || name == "generator")
        return true; // checked through the key text
    const PackingField* f = find_packing_field(name);
    if (!f)
        return false;
    switch (f->kind) {
    case PackingFieldKind::Seed: {
        const auto r = std::from_chars(value.data(), value.data() + value.size(), p.seed);
        if (r.ec != std::errc())
            rd.fail("bad seed");
        return true;
    }
    case PackingFieldKind::NoTension:
        p.material.no_tension =
            value == "spring_only" ? NoTension::SpringOnly : NoTension::TotalForce;
        return true;
    case PackingFieldKind::Real:
    case PackingFieldKind::Count:
    case PackingFieldKind::Flag:
        break;
    }
    double x = 0.0;
    const auto r = std::from_chars(value.data(), value.data() + value.size(), x);
    if (r.ec != std::errc())
        rd.fail("bad value of " + name);
    f->set(p, x);
    return true;
}

void read_header(LineReader& rd) {
    rd.expect(magic);
    const auto version = rd.count();
    if (version != static_cast<unsigned long long>(format_version))
        rd.fail("format version " + std::to_string(version) +
                " is not read by this program (it reads " + std::to_string(format_version) +
                ", whose bodies carry their boundary role); generate the packing again");
}

// The parameter lines, checked against the key they were saved with.
PackingParams read_params(LineReader& rd) {
    rd.expect("key");
    const std::string key = rd.word();
    PackingParams p;
    std::string key_text;
    const std::string defaults = packing_key_text(PackingParams{});
    const auto param_lines = std::count(defaults.begin(), defaults.end(), '\n');
    for (long k = 0; k < param_lines; ++k) {
        rd.expect("param");
        const std::string name = rd.word();
        const std::string value = rd.word();
        key_text += name + " " + value + "\n";
        if (!set_param(p, name, value, rd))
            rd.fail("unknown parameter '" + name + "'");
    }
    if (key_text != packing_key_text(p) || key != packing_key(p))
        rd.fail("parameters do not match the key (edited or from another version)");
    return p;
}

void read_report(LineReader& rd, PackingReport& r) {
    const auto report = [&](const char* name) {
        rd.expect("report");
        if (rd.word() != name)
            rd.fail(std::string("expected report ") + name);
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
}

Motion read_motion(LineReader& rd) {
    const std::string m = rd.word();
    for (Motion x : {Motion::Free, Motion::Fixed, Motion::Kinematic})
        if (m == motion_name(x))
            return x;
    rd.fail("unknown motion '" + m + "'");
}

BoundaryRole read_role(LineReader& rd) {
    const std::string r = rd.word();
    for (BoundaryRole x :
         {BoundaryRole::None, BoundaryRole::Base, BoundaryRole::LeftWall, BoundaryRole::RightWall})
        if (r == role_name(x))
            return x;
    rd.fail("unknown boundary role '" + r + "' (none, base, left_wall or right_wall)");
}

// The body lines; returns the number of discs.
std::size_t read_bodies(LineReader& rd, Packing& pk) {
    rd.expect("bodies");
    const auto nb = rd.count();
    std::size_t discs = 0;
    pk.bodies.reserve(nb);
    for (unsigned long long b = 0; b < nb; ++b) {
        rd.expect("body");
        BodyDef body;
        body.density = pk.params.density;
        body.motion = read_motion(rd);
        body.role = read_role(rd);
        const auto nd = rd.count();
        body.vx = rd.number(), body.vy = rd.number(), body.omega = rd.number();
        for (unsigned long long k = 0; k < nd; ++k) {
            rd.expect("disc");
            DiscDef d;
            d.x = rd.number(), d.y = rd.number(), d.radius = rd.number();
            if (!(d.radius > 0.0))
                rd.fail("disc radius must be > 0");
            body.discs.push_back(d);
        }
        discs += body.discs.size();
        pk.bodies.push_back(std::move(body));
    }
    return discs;
}

void read_contacts(LineReader& rd, Packing& pk, std::size_t discs) {
    rd.expect("contacts");
    const auto nc = rd.count();
    for (unsigned long long k = 0; k < nc; ++k) {
        rd.expect("contact");
        PackedContact c;
        const auto i = rd.count(), j = rd.count();
        if (i >= discs || j >= discs || i >= j)
            rd.fail("bad disc indices of a contact");
        c.disc_i = static_cast<std::uint32_t>(i);
        c.disc_j = static_cast<std::uint32_t>(j);
        c.nx = rd.number(), c.ny = rd.number(), c.shear_spring_force = rd.number();
        pk.contacts.push_back(c);
    }
}

} // namespace

std::string packing_key_text(const PackingParams& p) {
    std::ostringstream o;
    o << "format " << format_version << "\n"
      << "generator " << generator_version << "\n";
    for (const PackingField& f : packing_field_table()) {
        o << f.name << " ";
        switch (f.kind) {
        case PackingFieldKind::Real:
            o << exact(f.get(p));
            break;
        case PackingFieldKind::Count:
            o << static_cast<int>(f.get(p));
            break;
        case PackingFieldKind::Flag:
            o << (f.get(p) != 0.0 ? 1 : 0);
            break;
        case PackingFieldKind::Seed:
            o << p.seed;
            break;
        case PackingFieldKind::NoTension:
            o << no_tension_name(p.material.no_tension);
            break;
        }
        o << "\n";
    }
    return o.str();
}

std::string packing_key(const PackingParams& p) {
    const std::uint64_t h = core::fnv1a(packing_key_text(p), core::Fnv1a::dem_basis);
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

std::string packing_to_text(const Packing& pk) {
    std::ostringstream o;
    o << magic << " " << format_version << "\n";
    o << "key " << packing_key(pk.params) << "\n";
    std::istringstream params(packing_key_text(pk.params));
    for (std::string l; std::getline(params, l);)
        o << "param " << l << "\n";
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
    for (const BodyDef& b : pk.bodies) {
        o << "body " << motion_name(b.motion) << " " << role_name(b.role) << " " << b.discs.size()
          << " " << exact(b.vx) << " " << exact(b.vy) << " " << exact(b.omega) << "\n";
        for (const DiscDef& d : b.discs)
            o << "disc " << exact(d.x) << " " << exact(d.y) << " " << exact(d.radius) << "\n";
    }
    o << "contacts " << pk.contacts.size() << "\n";
    for (const PackedContact& c : pk.contacts)
        o << "contact " << c.disc_i << " " << c.disc_j << " " << exact(c.nx) << " " << exact(c.ny)
          << " " << exact(c.shear_spring_force) << "\n";
    o << "end\n";
    return o.str();
}

Packing packing_from_text(std::string_view text, const std::string& source) {
    LineReader rd(text, source);
    read_header(rd);
    Packing pk;
    pk.params = read_params(rd);
    read_report(rd, pk.report);
    const std::size_t discs = read_bodies(rd, pk);
    read_contacts(rd, pk, discs);
    rd.expect("end");
    // The measures follow from the bodies: recompute them.
    const PackingParams& p = pk.params;
    WorldSettings ws;
    ws.time_step = p.time_step;
    measure_packing(make_world(pk, ws), p, pk.report);
    pk.report.target_reached =
        std::abs(pk.report.interior.void_ratio - p.target_void_ratio) <= p.void_ratio_tolerance;
    return pk;
}

} // namespace rockshed::dem
