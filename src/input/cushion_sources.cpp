#include "rockshed/input/cushion_sources.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/input/data_table.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <optional>

namespace rockshed::input {

DensityMeasures read_density_measures(TableReader& cushion, double density) {
    DensityMeasures m;
    if ((m.max_dry_density = cushion.optional_number("max_dry_density")))
        // Degree of compaction (relative compaction) Dc = ρ_d/ρ_d,max with ρ_d,max from
        // the Proctor test (JIS A 1210; Das, Principles of Geotechnical Engineering, Sect.
        // "Relative compaction", R = γ_d(field)/γ_d,max(lab)).
        m.degree_of_compaction = 100.0 * density / *m.max_dry_density;

    const auto e_min = cushion.optional_number("min_void_ratio");
    const auto e_max = cushion.optional_number("max_void_ratio");
    const auto rho_s = cushion.optional_number("grain_density");
    if (!e_min && !e_max && !rho_s)
        return m;
    for (const char* key : {"min_void_ratio", "max_void_ratio", "grain_density"})
        if (!cushion.has(key))
            throw cushion.error(key, "missing: min_void_ratio, max_void_ratio and grain_density "
                                     "give Dr together");
    if (!(*e_max > *e_min))
        throw cushion.error(
            "max_void_ratio",
            fmt::format("must be greater than min_void_ratio = {:g} (got {:g})", *e_min, *e_max));
    if (!(*rho_s > density))
        throw cushion.error("grain_density",
                            fmt::format("must be greater than the dry density {:g} kg/m³ (got "
                                        "{:g} kg/m³): the void ratio would not be positive",
                                        density, *rho_s));
    // Phase relation of a dry soil: e = ρ_s/ρ_d − 1 (Das, Principles of Geotechnical
    // Engineering, "Weight-volume relationships": γ_d = G_s γ_w/(1 + e)).
    m.void_ratio = *rho_s / density - 1.0;
    m.min_void_ratio = e_min;
    m.max_void_ratio = e_max;
    m.grain_density = rho_s;
    // Relative density Dr = (e_max − e)/(e_max − e_min) (ASTM D4254, calculation of the
    // relative density; Das, Principles of Geotechnical Engineering, "Relative density").
    m.relative_density = 100.0 * (*e_max - *m.void_ratio) / (*e_max - *e_min);
    return m;
}

namespace {

// What a weak fit means for the Vσ a case uses: the warning of a regression with
// R² < 0.5 or fewer than 5 points.
std::optional<std::string> weak_fit_warning(const WaveSpeedSource& s) {
    const auto why = weak_fit_reason(s.fit, s.predictor);
    if (!why)
        return std::nullopt;
    const std::string width =
        s.fit.r2 < weak_fit_r2
            ? fmt::format("about the scatter of the data whatever {} is", keyword(s.predictor))
            : std::string("widened by the Student t factor of so few "
                          "points, and the line itself barely tested");
    return fmt::format(
        "the Vσ regression of {} on {} ({}) is weak: {}. Vσ = {:.1f} m/s is the line's value; "
        "Vσ itself is only known to its 95 % prediction interval [{:.1f}, {:.1f}] m/s, {}: "
        "check the design at both ends of that interval ([sweep] of wave_speed, or "
        "[uncertainty.wave_speed] distribution = \"regression\"), or measure Vσ with a drop "
        "test on this cushion",
        s.material, keyword(s.predictor), s.data_file, *why, s.value, s.prediction_low,
        s.prediction_high, width);
}

// The likely slip behind a density measure derived outside the line's data: a density
// (the cushion's or the Proctor maximum) in t/m³ given as kg/m³, or one density for the
// other. "" when the measure was given, not derived.
std::string likely_density_slip(bool dc, double value, const DensityMeasures& m) {
    if (dc && m.max_dry_density) {
        const double rho_max = *m.max_dry_density;
        const double rho = value / 100.0 * rho_max;
        std::string hint;
        if (rho_max < 10.0)
            hint = fmt::format(": max_dry_density = {:g} kg/m³ looks like t/m³ (did you mean "
                               "\"{:g} t/m3\"?)",
                               rho_max, rho_max);
        else if (rho < 10.0)
            hint = fmt::format(": density = {:g} kg/m³ looks like t/m³ (did you mean \"{:g} "
                               "t/m3\"?)",
                               rho, rho);
        else if (value > 100.0)
            hint = fmt::format(": ρ = {:g} kg/m³ is denser than ρ_max = {:g} kg/m³ (a wet density "
                               "for the dry one, or the two swapped?)",
                               rho, rho_max);
        else
            hint = fmt::format(": ρ = {:g} kg/m³ and ρ_max = {:g} kg/m³ (a unit weight, a wet or "
                               "a grain density for a dry density?)",
                               rho, rho_max);
        return fmt::format("; the likely slip is a density{}", hint);
    }
    if (!dc && m.void_ratio)
        return fmt::format("; the likely slip is a density: e = ρ_s/ρ − 1 = {:.3f} from density "
                           "and grain_density (a density in t/m³, or a wet density?), or a void "
                           "ratio",
                           *m.void_ratio);
    return "";
}

} // namespace

WaveSpeedSource read_wave_speed_regression(TableReader& table, const std::string& case_dir,
                                           const DensityMeasures& measures,
                                           std::vector<std::string>& warnings) {
    // [cushion] wave_speed = { data = "...", material = "sand", predictor = "Dr", value = 27.6,
    //                          allow_extrapolation = false }
    const std::string data = table.string("data");
    const std::string material = table.string("material");
    const std::string predictor_key = table.one_of("predictor");
    const std::optional<double> given = table.optional_number("value");
    const bool allow_extrapolation = table.boolean_or("allow_extrapolation", false);
    table.finish();

    namespace fs = std::filesystem;
    const DensityPredictor predictor = parse_density_predictor(predictor_key);
    const bool dc = predictor == DensityPredictor::Dc;
    const std::optional<double> derived =
        dc ? measures.degree_of_compaction : measures.relative_density;
    const char* derived_from =
        dc ? "[cushion] density and max_dry_density (Dc = ρ/ρ_max)"
           : "[cushion] density, min_void_ratio, max_void_ratio and grain_density (Dr)";
    if (!given && !derived)
        throw table.error("value", fmt::format("missing: give value ({} in %), or {} to derive it",
                                               predictor_key,
                                               dc ? "[cushion] max_dry_density"
                                                  : "[cushion] min_void_ratio, "
                                                    "max_void_ratio and "
                                                    "grain_density"));
    // One decimal is how Dc and Dr are printed (seed paper Table 2): a closer value is the same.
    if (given && derived && std::fabs(*given - *derived) > 0.05)
        throw table.error(
            "value", fmt::format("{} = {:g} % contradicts {} = {:.2f} % from {}; give one of them",
                                 predictor_key, *given, predictor_key, *derived, derived_from));
    const double value = given ? *given : *derived;

    const fs::path data_path =
        fs::path(data).is_absolute() ? fs::path(data) : fs::path(case_dir) / data;
    std::error_code ec;
    if (!fs::is_regular_file(data_path, ec))
        throw table.error(
            "data", fs::path(data).is_absolute()
                        ? fmt::format("no such data file {}", data)
                        : fmt::format("no such data file \"{}\" (a relative path is relative to "
                                      "the case file's folder: {})",
                                      data, data_path.lexically_normal().string()));

    // Errors inside the data file name the data file, its line and column; errors of
    // the case's choices point at the case key.
    const DataTable points_table = DataTable::read(data_path.lexically_normal().string());
    if (!has_material(points_table, material)) {
        std::string list;
        for (const auto& m : materials(points_table))
            list += (list.empty() ? "" : ", ") + fmt::format("\"{}\"", m);
        throw table.error("material", fmt::format("unknown material \"{}\" in {}; it has {}",
                                                  material, points_table.file(), list));
    }
    const WaveSpeedPoints points = select_points(points_table, material, predictor);
    core::LinearFit fit;
    try {
        fit = core::fit_line(points.density, points.wave_speed);
    } catch (const std::exception& e) { // ParameterError or ComputationError: the data's fault
        throw table.error("material",
                          fmt::format("{}: material \"{}\", predictor {}: {}", points.file,
                                      points.material, predictor_key, e.what()));
    }
    core::LinePrediction p;
    try {
        p = core::predict(fit, value, allow_extrapolation);
    } catch (const std::exception& e) { // ParameterError or ComputationError (the t quantile)
        throw table.error(
            "value",
            fmt::format(
                "{} ({} of {} in {}{}){}; if the value is right, set allow_extrapolation = "
                "true to use the line outside its data",
                e.what(), predictor_key, points.material, points.file,
                given ? ""
                      : fmt::format(", {} = {:.1f} % from {}", predictor_key, value, derived_from),
                given ? "" : likely_density_slip(dc, value, measures)));
    }
    if (!(p.value > 0.0))
        throw table.error("value", fmt::format("the fitted Vσ at {} = {} % is {:.1f} m/s, not > 0",
                                               predictor_key, value, p.value));
    WaveSpeedSource src;
    src.kind = WaveSpeedKind::Regression;
    src.value = p.value;
    src.data_file = points.file;
    src.material = points.material;
    src.predictor = predictor;
    src.predictor_value = value;
    using Origin = PredictorOrigin;
    src.predictor_origin = given ? Origin::Given : dc ? Origin::MaxDryDensity : Origin::VoidRatios;
    src.prediction_low = p.low;
    src.prediction_high = p.high;
    src.extrapolated = p.extrapolated;
    src.allow_extrapolation = allow_extrapolation;
    src.fit = std::move(fit);
    if (auto w = weak_fit_warning(src))
        warnings.push_back(std::move(*w));
    return src;
}

std::vector<std::string> dem_calibration_mismatches(TableReader& table, const CalibratedCase& c) {
    // Tolerances (docs/dem.md, "A calibrated Vσ in a field case"): Vσ rises by about 12 m/s
    // per % of Dc on the seed paper's sand line, so 2 % of density is about 20 m/s, the
    // line's own prediction error; the loading window that sets the calibrated Vσ scales
    // with the block and the cushion, so 10 % of D or T changes what it averages.
    const double rho = table.number("density");
    const std::optional<double> d = table.optional_number("diameter");
    const std::optional<double> t = table.optional_number("thickness");
    const bool plane = table.optional_one_of("dimension").value_or("2d") == "2d";
    table.finish();
    std::vector<std::string> out;
    auto differs = [&](const char* what, const char* unit, double calibrated, double here,
                       double tolerance, const char* why) {
        const double rel = here / calibrated - 1.0;
        if (std::fabs(rel) > tolerance)
            out.push_back(fmt::format(
                "[cushion] wave_speed was calibrated by the DEM with {} {:g} {}; this case has "
                "{:g} {} ({:+.1f} %, more than {:g} %): {}; recalibrate for this case",
                what, calibrated, unit, here, unit, 100.0 * rel, 100.0 * tolerance, why));
    };
    differs("a cushion density", "kg/m³", rho, c.density, 0.02,
            "Vσ rises steeply with the density (about 12 m/s per % of Dc on the seed paper's sand "
            "line)");
    if (d)
        differs("a block diameter", "m", *d, c.diameter, 0.10,
                "the calibrated Vσ is read over a loading window that scales with the block");
    if (t)
        differs("a cushion thickness", "m", *t, c.thickness, 0.10,
                "the calibrated Vσ is read before the wave from the base returns, which the "
                "thickness sets");
    if (plane != c.plane)
        out.push_back(fmt::format(
            "[cushion] wave_speed was calibrated on a {} DEM and this case is {}: a plane disc "
            "packing's Vσ is not a 3D cushion's (nor the reverse); calibrate in the case's "
            "dimension or check the Vσ against a drop test",
            plane ? "2D" : "3D", c.plane ? "2D" : "3D"));
    return out;
}

core::DesignInputs read_design_inputs(TableReader& codes) {
    // [codes]: every value in SI except the friction angle (degrees, as the manuals give it).
    core::DesignInputs in;
    in.lame_constant = codes.optional_number("lame_constant");
    in.plate_load_modulus = codes.optional_number("plate_load_modulus");
    if (auto phi = codes.optional_number("friction_angle"))
        in.friction_angle = units::deg_to_rad(*phi);
    in.unit_weight = codes.optional_number("unit_weight");
    in.contact_modulus = codes.optional_number("contact_modulus");
    in.block_radius = codes.optional_number("block_radius");
    in.block_mass = codes.optional_number("block_mass");

    const auto alpha = codes.optional_number("alpha");
    const auto form = codes.optional_one_of("alpha_form");
    if (alpha && form)
        throw codes.error("alpha_form", "give either alpha or alpha_form, not both");
    if (alpha) {
        in.alpha_rule = core::AlphaRule::Given;
        in.alpha = *alpha;
    } else if (form) {
        in.alpha_rule = *form == "D_over_T_pow_0.5" ? core::AlphaRule::SqrtDOverT
                                                    : core::AlphaRule::TOverDPower;
    }
    codes.finish();
    return in;
}

} // namespace rockshed::input
