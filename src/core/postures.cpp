#include "rockshed/core/postures.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"

#include <cmath>
#include <string>

namespace rockshed::core {

const std::vector<PostureEntry>& posture_table() {
    static const std::vector<PostureEntry> table{
        {Posture::Sphere, "sphere", "rounded side (sphere)",
         "hemisphere: the sphere of the block's volume, D = (6V/π)^(1/3)"},
        {Posture::FlatFace, "flat-face", "flat face",
         "flat: the disc of a face of the cube of the block's volume, D = 2a/√π"},
        {Posture::Corner, "corner", "corner",
         "cone: the cube's vertex along its diagonal, apex 84.57°, D = a·√(3√3/π)"},
    };
    return table;
}

const PostureEntry& posture_entry(Posture kind) {
    for (const auto& e : posture_table())
        if (e.kind == kind)
            return e;
    throw ParameterError("posture", "unknown posture");
}

double cube_corner_apex_angle() {
    // Section of a cube's corner at depth h along the diagonal: (3√3/2) h²; of a cone of
    // half-angle α: π h² tan²α. Equal: tan²α = 3√3/(2π).
    return 2.0 * std::atan(std::sqrt(3.0 * std::sqrt(3.0) / (2.0 * units::pi)));
}

ShapeParameters posture_shape(Posture posture, double mass, double rock_density) {
    if (!(mass > 0.0) || !std::isfinite(mass))
        throw ParameterError("mass", "a natural block needs a mass > 0 kg");
    if (!(rock_density > 0.0) || !std::isfinite(rock_density))
        throw ParameterError("rock_density", "a natural block needs a rock density > 0 kg/m³");
    const double volume = mass / rock_density;
    const double edge = std::cbrt(volume); // the cube of the same volume
    ShapeParameters s;
    switch (posture) {
    case Posture::Sphere:
        s.kind = ShapeKind::Hemisphere;
        s.diameter = std::cbrt(6.0 * volume / units::pi); // V = π D³ / 6
        break;
    case Posture::FlatFace:
        s.kind = ShapeKind::Flat;
        s.diameter = 2.0 * edge / std::sqrt(units::pi); // π D²/4 = a²
        break;
    case Posture::Corner:
        s.kind = ShapeKind::Cone;
        s.apex_angle = cube_corner_apex_angle();
        // π D²/4 = (3√3/4) a², the regular hexagon of side a/√2 (the largest diagonal section).
        s.diameter = edge * std::sqrt(3.0 * std::sqrt(3.0) / units::pi);
        break;
    }
    return s;
}

bool sizes_from_mass(ShapeKind kind) {
    return kind == ShapeKind::Hemisphere || kind == ShapeKind::Flat;
}

ShapeParameters shape_from_mass(ShapeParameters shape, double mass, double rock_density,
                                Dimension dim) {
    if (!sizes_from_mass(shape.kind))
        throw ParameterError(
            "size_from_mass",
            "shape \"" + std::string(shape_entry(shape.kind).keyword) +
                "\" does not take its size from its mass (hemisphere and flat do)");
    const bool flat = shape.kind == ShapeKind::Flat;
    if (dim == Dimension::Axisymmetric3D) {
        // The same equivalences as the sphere and the flat face of the posture envelope.
        shape.diameter =
            posture_shape(flat ? Posture::FlatFace : Posture::Sphere, mass, rock_density).diameter;
        return shape;
    }
    posture_shape(Posture::Sphere, mass, rock_density); // the same checks of M and ρ_r
    const double area = mass / rock_density;            // per metre of depth [m²/m]
    // 2D: the circular cylinder π D²/4 = A, the square prism D² = A.
    shape.diameter = flat ? std::sqrt(area) : std::sqrt(4.0 * area / units::pi);
    return shape;
}

std::string_view posture_rule_name(PostureRule rule) {
    switch (rule) {
    case PostureRule::FiniteCushion:
        return "the largest F_t of the finite cushion";
    case PostureRule::TransmittedForce:
        return "the largest F_t of the transmitted-force model";
    case PostureRule::FirstWave:
        break;
    }
    return "the largest first-wave F_f";
}

namespace {

// a governs before b (evaluate_envelope's rule).
bool governs_before(const PostureOutcome& a, const PostureOutcome& b, PostureRule rule) {
    if (rule == PostureRule::FiniteCushion) {
        const bool ra = a.finite->regime == CushionRegime::ReachesSlab;
        const bool rb = b.finite->regime == CushionRegime::ReachesSlab;
        if (ra != rb)
            return ra;
        return a.finite->peak_transmitted_force > b.finite->peak_transmitted_force;
    }
    if (a.reaches_slab() != b.reaches_slab())
        return a.reaches_slab();
    const bool loads = a.slab && b.slab && !a.reaches_slab();
    if (loads)
        return a.slab->peak_transmitted_force > b.slab->peak_transmitted_force;
    return a.first_wave.peak_force > b.first_wave.peak_force;
}

} // namespace

namespace {

// A posture's model that refuses it (a ParameterError or a ComputationError, kept as its
// kind): "posture corner (cone, D = 2.07 m): the transmitted-force model: <why>".
struct Refusal {
    bool parameter = false; ///< a ParameterError (else a ComputationError)
    std::string key;        ///< its key, for a ParameterError
    std::string what;
};

template <class Run>
void run_stage(const PostureOutcome& o, const char* model, std::optional<Refusal>& refused,
               Run&& run) {
    const std::string where = "posture " + std::string(posture_entry(o.posture).keyword) + " (" +
                              std::string(shape_entry(o.shape.kind).keyword) +
                              ", D = " + message_number(o.shape.diameter, 4) + " m): " + model +
                              ": ";
    try {
        run();
    } catch (const ParameterError& e) {
        refused = Refusal{true, e.key(), where + e.what()};
    } catch (const ComputationError& e) {
        refused = Refusal{false, {}, where + e.what()};
    }
}

// Every posture's refusal in one error, of the first refusal's kind: the envelope names
// the governing posture only when every posture has its numbers (docs/model.md, "Block
// postures").
[[noreturn]] void refuse(const std::vector<Refusal>& refusals) {
    std::string what;
    for (const Refusal& r : refusals)
        what += (what.empty() ? "" : "; ") + r.what;
    if (refusals.front().parameter)
        throw ParameterError(refusals.front().key, what);
    throw ComputationError(what);
}

} // namespace

PostureEnvelope evaluate_envelope(const ImpactModel& model, double rock_density,
                                  const SolverSettings& solver, TransmissionSettings settings,
                                  std::optional<FiniteCushionSettings> finite) {
    SolverSettings summary_only = solver;
    summary_only.keep_waveform = false; // the same summary, bit for bit
    settings.keep_waveform = false;
    const bool run_finite = finite && model.thickness > 0.0;
    if (run_finite)
        finite->keep_waveform = false;
    PostureEnvelope env;
    env.rule = run_finite              ? PostureRule::FiniteCushion
               : model.thickness > 0.0 ? PostureRule::TransmittedForce
                                       : PostureRule::FirstWave;
    std::vector<Refusal> refusals; // every posture is run, and every refusal named
    for (const auto& e : posture_table()) {
        PostureOutcome o;
        o.posture = e.kind;
        o.shape = posture_shape(e.kind, model.mass, rock_density);
        ImpactModel m = model;
        std::optional<Refusal> refused;
        run_stage(o, "its equivalent shape", refused,
                  [&] { m.block.profile = make_profile(o.shape); });
        if (!refused)
            run_stage(o, "the first wave", refused,
                      [&] { o.first_wave = simulate_impact(m, summary_only).summary; });
        if (!refused)
            run_stage(o, "the transmitted-force model", refused,
                      [&] { o.slab = slab_load(m, o.first_wave, settings); });
        if (!refused && run_finite)
            run_stage(o, "the finite cushion", refused,
                      [&] { o.finite = finite_cushion(m, o.first_wave, *finite); });
        if (refused)
            refusals.push_back(std::move(*refused));
        env.postures.push_back(std::move(o));
    }
    if (!refusals.empty())
        refuse(refusals);
    for (std::size_t i = 1; i < env.postures.size(); ++i)
        if (governs_before(env.postures[i], env.postures[env.governing], env.rule))
            env.governing = i;
    return env;
}

} // namespace rockshed::core
