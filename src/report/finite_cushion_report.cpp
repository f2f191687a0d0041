// The finite cushion's results and the slab's p(r, t) (finite_cushion_report.hpp).
#include "rockshed/report/finite_cushion_report.hpp"

#include "rockshed/core/units.hpp"
#include "rockshed/report/number_format.hpp"
#include "rockshed/report/report.hpp"

#include <fmt/format.h>

namespace rockshed::report {

namespace {

namespace show = report::show;
namespace u = units;

bool plane(core::Dimension d) {
    return d == core::Dimension::Plane2D;
}

} // namespace

std::string finite_cushion_status(const std::optional<core::FiniteCushionResult>& fc) {
    if (!fc)
        return "not run (needs: cushion.thickness)";
    return fc->within_validated_range ? "ok" : "extrapolated (see the warnings)";
}

std::string cushion_regime_keyword(const std::optional<core::FiniteCushionResult>& fc) {
    return fc ? std::string(core::cushion_regime_entry(fc->regime).keyword) : std::string();
}

std::string slab_models_note(const std::optional<core::TransmissionResult>& slab,
                             const std::optional<core::FiniteCushionResult>& fc,
                             double first_wave_penetration, double thickness, core::Dimension dim) {
    if (!slab || !fc)
        return "";
    const bool finite_reaches = fc->regime == core::CushionRegime::ReachesSlab;
    if (slab->valid != finite_reaches)
        return ""; // they agree: both on the slab, or both off it
    const std::string fu = force_unit(dim);
    const auto kn = [&](double f, const char* what) {
        return format_number(u::to_kN(f), 1, what) + " " + fu;
    };
    const std::string design = fmt::format(
        "The design figures are the finite cushion's, F_f = {} and F_t = {}{}",
        kn(fc->peak_block_force, "finite F_f"), kn(fc->peak_transmitted_force, "finite F_t"),
        fc->within_validated_range ? "" : " (extrapolated: see its warnings)");
    if (!slab->valid)
        return fmt::format(
            "the two models of the load on the slab disagree: the transmitted-force model gives "
            "no F_t, its first wave (which knows no base) going {} m deep, past T = {} m; the "
            "finite cushion, whose layer under the block stiffens as it thins, stops the block "
            "at S = {} m ({}). {}: it is the model that knows the slab (docs/model.md, \"The "
            "finite cushion\")",
            format_number(first_wave_penetration, 3, "penetration"),
            format_number(thickness, 3, "thickness"), format_number(fc->penetration, 3, "S"),
            cushion_regime_keyword(fc), design);
    return fmt::format(
        "the two models of the load on the slab disagree: the transmitted-force model gives F_t = "
        "{} with the block off the slab, the finite cushion has the block compact the layer under "
        "it to h_c = {} m (reaches_slab). {}, a bound and not a prediction: the model that knows "
        "the layer's compaction has the block on the slab, the other cannot see it "
        "(docs/model.md, \"The finite cushion\"); a thicker cushion keeps it off",
        kn(slab->peak_transmitted_force, "F_t"), format_number(fc->compacted_thickness, 3, "h_c"),
        design);
}

report::Record finite_cushion_results(const std::optional<core::FiniteCushionResult>& fc,
                                      core::Dimension dim) {
    const std::string fu = force_unit(dim);
    report::Record r{"Results (finite cushion: the block feels the slab; the design block force, "
                     "docs/model.md)",
                     {},
                     show::all};
    const bool ok = fc.has_value();
    const core::FiniteCushionResult f = ok ? *fc : core::FiniteCushionResult{};
    auto add = [&](const char* key, const std::string& label, bool has, double si,
                   const std::string& unit, int decimals, report::Conversion to = nullptr) {
        report::Column col = quantity(label, unit, key, decimals, to);
        col.null_if_absent = true;
        r.add(col, has ? Cell::number(si) : Cell());
    };
    const bool bound = ok && f.regime == core::CushionRegime::ReachesSlab;
    r.add(text_column("regime", "cushion_regime"),
          ok ? Cell::text(cushion_regime_keyword(fc)) : Cell());
    add("peak_force_finite_cushion_N",
        bound ? "peak impact force F_f (a bound: the block reaches the slab)"
              : "peak impact force F_f (finite cushion)",
        ok, f.peak_block_force, fu, 1, u::to_kN);
    add("time_to_peak_finite_cushion_s", "time to peak F_f", ok, f.time_to_peak_block_force, "ms",
        3, u::to_ms);
    add("penetration_finite_cushion_m", "deepest penetration S", ok, f.penetration, "m", 4);
    add("peak_transmitted_force_finite_cushion_N",
        bound ? "peak transmitted force F_t (the same bound)" : "peak transmitted force F_t", ok,
        f.peak_transmitted_force, fu, 1, u::to_kN);
    add("time_to_peak_transmitted_finite_cushion_s", "time to peak F_t", ok,
        f.time_to_peak_transmitted, "ms", 3, u::to_ms);
    add("transmitted_to_impact_ratio_finite_cushion", "F_t / F_f", ok, f.transmitted_to_block_ratio,
        "", 3);
    add("slab_pressure_radius_50_m",
        plane(dim) ? "half-width holding 50 % of F_t" : "radius holding 50 % of F_t", ok,
        f.radius_50, "m", 3);
    add("slab_pressure_radius_90_m",
        plane(dim) ? "half-width holding 90 % of F_t" : "radius holding 90 % of F_t", ok,
        f.radius_90, "m", 3);
    add("slab_axis_pressure_finite_cushion_Pa", "pressure on the slab under the impact", ok,
        f.axis_pressure, "kPa", 1, u::to_kPa);
    add("layer_reaction_at_peak_N", "the layer's reaction R_s at the peak of F_f", ok,
        f.layer_reaction_at_peak, fu, 1, u::to_kN);
    add("bearing_resistance_at_peak_N", "the sand's bearing resistance R_b at the peak of F_f", ok,
        f.bearing_at_peak, fu, 1, u::to_kN);
    add("second_wave_time_finite_cushion_s", "second wave on the block: time",
        ok && f.second_wave_found, f.second_wave_time, "ms", 3, u::to_ms);
    add("second_wave_peak_force_finite_cushion_N", "second wave on the block: peak",
        ok && f.second_wave_found, f.second_wave_peak_force, fu, 1, u::to_kN);
    r.add(text_column("in the validated range", "finite_cushion_validated"),
          ok ? Cell::flag(f.within_validated_range) : Cell());
    r.add(text_column("finite cushion", "finite_cushion_status"),
          Cell::text(finite_cushion_status(fc)));
    return r;
}

std::string slab_pressure_csv(const input::Case& c, const core::SlabPressureHistory& h,
                              const core::FiniteCushionResult& fc) {
    const bool two_d = plane(c.impact_model.block.dimension);
    std::string out = fmt::format(
        "# rockshed slab pressure p({}, t): case {}\n"
        "# finite cushion (docs/model.md), regime {}; SI: t from the first contact [s], {} "
        "[m], p over the static load [Pa]{}; bound = 1: the reaches_slab bounding force\n",
        two_d ? "x" : "r", c.file, core::cushion_regime_entry(fc.regime).keyword,
        two_d ? "x from the impact point" : "r from the impact axis",
        two_d ? ", per metre of depth (2D)" : "");
    out += two_d ? "t_s,x_m,p_Pa,transmitted_force_N_per_m,bound\n"
                 : "t_s,r_m,p_Pa,transmitted_force_N,bound\n";
    for (std::size_t i = 0; i < h.times.size(); ++i)
        for (std::size_t j = 0; j < h.radii.size(); ++j)
            out += fmt::format("{},{},{},{},{}\n", format_exact(h.times[i], "t"),
                               format_exact(h.radii[j], "r"), format_exact(h.at(i, j), "p"),
                               format_exact(h.force[i], "F_t"), h.bound[i] ? 1 : 0);
    return out;
}

} // namespace rockshed::report
