// `rockshed report`: the sections of one case's report as one document (the HTML page
// renders it, and so do text and Markdown).
#include "rockshed/report/case_report.hpp"

#include "rockshed/core/units.hpp"
#include "rockshed/report/finite_cushion_report.hpp"
#include "rockshed/report/report.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <tuple>

namespace rockshed::report {

namespace {

namespace u = units;
namespace show = report::show;
using report::Cell;
using report::quantity;
using report::text_column;

bool plane(const input::Case& c) {
    return c.impact_model.block.dimension == core::Dimension::Plane2D;
}

std::string n3(double x) {
    return format_number(x, Precision::significant(3), "validity range");
}

// F_f: the seed paper's first wave; where Vσ comes from.
std::pair<std::string, std::string> first_wave_regime(const input::Case& c,
                                                      const core::ImpactSummary& s) {
    std::string validity = fmt::format(
        "seed paper Sect. 5.1 model with Vσ = {} m/s ({}): first (main) wave only, no static "
        "bearing, no wave reflected from the base",
        format_number(c.impact_model.wave_speed, 1, "Vσ"), input::keyword(c.wave_speed.kind));
    if (c.wave_speed.kind == input::WaveSpeedKind::Regression)
        validity += fmt::format("; Vσ from a regression, known to its 95 % prediction interval "
                                "[{}, {}] m/s: see the results at its ends",
                                format_number(c.wave_speed.prediction_low, 1, "low"),
                                format_number(c.wave_speed.prediction_high, 1, "high"));
    return {s.first_wave_complete ? "first wave, complete"
                                  : "first wave cut short (the run stopped before its end)",
            validity};
}

// F_t: inside or outside the range the transmitted-force model was calibrated on.
std::pair<std::string, std::string> slab_regime(const input::Case& c,
                                                const std::optional<core::TransmissionResult>& t) {
    if (!t)
        return {slab_load_regime(t), "needs the cushion thickness T ([cushion] thickness)"};
    if (!t->valid)
        return {slab_load_regime(t),
                "no transmitted force is computed for a block striking the slab"};
    const core::TransmissionValidity v = core::transmission_validity();
    std::string validity = fmt::format(
        "Π = {} (calibrated {}–{}), D/T = {} (calibrated {}–{}); within its range the model "
        "reproduces the 2D DEM's F_t within 11.3 % (docs/slab-load.md)",
        n3(t->pulse_ratio), n3(v.min_pulse_ratio), n3(v.max_pulse_ratio), n3(t->size_ratio),
        n3(v.min_size_ratio), n3(v.max_size_ratio));
    if (!plane(c))
        validity += "; 3D: the axisymmetric form of the 2D calibration, a plausibility estimate";
    return {slab_load_regime(t), validity};
}

// S: how deep into the cushion the block goes.
std::pair<std::string, std::string> penetration_regime(const input::Case& c,
                                                       const core::ImpactSummary& s) {
    const double T = c.impact_model.thickness;
    if (!(T > 0.0))
        return {"depth not checked", "the case gives no cushion thickness T"};
    const double ratio = s.penetration_at_end / T;
    const std::string validity =
        fmt::format("S/T = {}; the model does not include the cushion's base (seed paper "
                    "Sect. 5.2.2)",
                    format_number(ratio, 2, "S/T"));
    if (ratio >= 1.0)
        return {"the block reaches the slab (S ≥ T)", validity};
    if (ratio > 0.5)
        return {"deep: beyond half the cushion (S > T/2)", validity};
    return {"within the upper half of the cushion (S ≤ T/2)", validity};
}

// The part of `doc` under `key` (a table's, list's or object's key; a record's caption).
const report::Node* find_part(const report::Document& doc, const std::string& key) {
    for (const auto& n : doc.body) {
        if (const auto* r = std::get_if<report::Record>(&n.part); r && r->caption == key)
            return &n;
        if (const auto* t = std::get_if<report::Table>(&n.part); t && t->key == key)
            return &n;
        if (const auto* l = std::get_if<report::List>(&n.part); l && l->key == key)
            return &n;
        if (const auto* o = std::get_if<report::Object>(&n.part); o && o->key == key)
            return &n;
    }
    return nullptr;
}

const report::Node& part_of(const report::Document& doc, const std::string& key) {
    if (const report::Node* n = find_part(doc, key))
        return *n;
    throw std::logic_error("case report: the report has no part " + key);
}

// A part without its caption (its section gives the heading).
report::Node uncaptioned(report::Node n) {
    std::visit(
        [](auto& part) {
            if constexpr (requires { part.caption; })
                part.caption.clear();
        },
        n.part);
    return n;
}

report::Object section(std::string key, std::string caption, std::vector<report::Node> parts) {
    return report::Object{std::move(key), std::move(caption), std::move(parts), show::human};
}

std::vector<std::string> assumptions(const input::Case& c) {
    const std::string percent = format_significant(100.0 * c.solver.end_fraction);
    std::vector<std::string> out = {
        "The stress under the block is σ = ρ·Vσ·v (one-dimensional stress wave, seed paper Sect. "
        "5.1); only the normal stress on the contact surface and only its upward component are "
        "counted (Figs. 11–12).",
        "Vσ is an effective property of the cushion under this kind of loading (measured, fitted "
        "to density, or calibrated with the DEM), not a small-strain wave speed.",
        (c.solver.end_criterion == core::EndCriterion::Velocity
             ? "The first wave ends when v − v_c has fallen to " + percent + " % of v0 − v_c"
             : "The first wave ends when F − M·g has fallen to " + percent +
                   " % of its peak value") +
            "; durations depend on that choice, peaks do not."};
    if (plane(c))
        out.push_back("2D plane strain: mass, force, impulse and areas are per metre of depth.");
    return out;
}

} // namespace

report::Object design_values(const input::Case& c, const core::ImpactResult& r,
                             const std::optional<core::TransmissionResult>& slab,
                             const CompareReport* compare,
                             const std::optional<studies::WaveSpeedEnds>& ends,
                             const std::optional<core::FiniteCushionResult>& finite) {
    const core::ImpactSummary& s = r.summary;
    const std::string fu = force_unit(c.impact_model.block.dimension);
    report::Record values{"", {}, show::human};
    values.add(quantity("peak impact force on the block F_f", fu, "peak_force_N", 1, u::to_kN),
               Cell::number(s.peak_force));
    report::Column ft =
        quantity("peak force on the slab F_t", fu, "peak_transmitted_force_N", 1, u::to_kN);
    const bool has_ft = slab && slab->valid;
    values.add(ft, has_ft ? Cell::number(slab->peak_transmitted_force) : Cell());
    values.add(quantity("penetration at the end of the first wave S", "m", "max_penetration_m", 4),
               Cell::number(s.penetration_at_end));
    if (finite) { // the finite cushion: the block feels the slab (docs/model.md)
        values.add(quantity("design block force F_f (finite cushion)", fu,
                            "peak_force_finite_cushion_N", 1, u::to_kN),
                   Cell::number(finite->peak_block_force));
        values.add(quantity("force on the slab F_t (finite cushion)", fu,
                            "peak_transmitted_force_finite_cushion_N", 1, u::to_kN),
                   Cell::number(finite->peak_transmitted_force));
        values.add(quantity("deepest penetration S (finite cushion)", "m",
                            "penetration_finite_cushion_m", 4),
                   Cell::number(finite->penetration));
    }
    if (ends) // beside the central values: what the regression leaves open
        for (const auto& [name, key, low, high] :
             {std::tuple{"F_f", "peak_force", Cell::number(ends->low.peak_force),
                         Cell::number(ends->high.peak_force)},
              std::tuple{"F_t", "peak_transmitted_force", Cell::number(ends->low.transmitted_force),
                         Cell::number(ends->high.transmitted_force)}})
            for (const auto& [end, value] : {std::pair{"low", low}, std::pair{"high", high}})
                values.add(
                    quantity(fmt::format("{} at the {} end of Vσ's 95 % interval", name, end), fu,
                             fmt::format("{}_at_wave_speed_{}_N", key, end), 1, u::to_kN),
                    value);
    if (c.impact_model.thickness > 0.0)
        values.add(quantity("cushion thickness T", "m", "thickness_m", 3),
                   Cell::number(c.impact_model.thickness));
    if (c.envelope)
        values.add(text_column(fmt::format("governing posture (by {})",
                                           core::posture_rule_name(c.envelope->rule)),
                               ""),
                   Cell::text(std::string(
                       core::posture_entry(c.envelope->governing_posture().posture).name)));

    report::Table regimes{
        "regimes",
        "Regime and validity",
        {text_column("value", ""), text_column("regime", ""), text_column("validity", "")},
        {},
        {},
        show::human};
    for (const auto& [name, rv] :
         {std::pair{"F_f", first_wave_regime(c, s)}, std::pair{"F_t", slab_regime(c, slab)},
          std::pair{"S", penetration_regime(c, s)}})
        regimes.add_row({Cell::text(name), Cell::text(rv.first), Cell::text(rv.second)});
    if (finite)
        regimes.add_row(
            {Cell::text("F_f, F_t, S (finite cushion)"),
             Cell::text(std::string(core::cushion_regime_entry(finite->regime).meaning)),
             Cell::text(finite->within_validated_range
                            ? "inside the finite cushion's validated range (docs/model.md)"
                            : "extrapolated: see the warnings")});

    std::vector<std::string> warnings = case_and_run_warnings(c, s, slab, finite);
    if (compare)
        for (std::string& w : penetration_warnings(*compare))
            warnings.push_back(std::move(w));
    report::List warned = report::warnings_list(std::move(warnings), show::human);
    warned.caption = "Warnings";
    std::vector<report::Node> parts{values, regimes, warned};
    // The two slab models disagreeing on the block reaching the slab: which one to use.
    if (std::string n = slab_models_note(slab, finite, s.penetration_at_end,
                                         c.impact_model.thickness, c.impact_model.block.dimension);
        !n.empty()) {
        report::List which = report::notes_list({std::move(n)}, show::human);
        which.caption = "Which model to use";
        parts.push_back(std::move(which));
    }
    return section("design", "Design values", std::move(parts));
}

report::Document case_report_document(const HtmlReportInputs& in) {
    if (!in.case_data || !in.result)
        throw std::logic_error("case report: case and result are required");
    const input::Case& c = *in.case_data;
    const std::optional<core::TransmissionResult> no_slab;
    const std::optional<core::TransmissionResult>& slab = in.slab ? *in.slab : no_slab;
    const std::optional<core::FiniteCushionResult> no_finite;
    const std::optional<core::FiniteCushionResult>& finite = in.finite ? *in.finite : no_finite;
    const report::Document impact =
        impact_document(c, *in.result, in.version, slab, in.wave_speed_ends, finite);
    std::optional<report::Document> cmp;
    if (in.compare)
        cmp = compare_document(*in.compare);

    report::Document doc;
    const std::string title = c.title.empty() ? c.file : c.title;
    doc.title = "Impact force on the block: " + title;
    doc.meta = {fmt::format("rockshed {} · {} · case file {} · {} · model of the seed paper "
                            "(Sect. 5.1): σ = ρ·Vσ·v, F = σ·A′(S)",
                            in.version, in.date, c.file,
                            dimension_phrase(c.impact_model.block.dimension))};
    doc.add(design_values(c, *in.result, slab, in.compare, in.wave_speed_ends, finite));
    doc.add(section("inputs", "Inputs",
                    std::get<report::Object>(part_of(impact, "inputs").part).parts));
    doc.add(section(
        "results", "Results (first wave)",
        {uncaptioned(part_of(impact, "Results (first wave)")),
         report::Paragraph{fmt::format("integration steps: {}", in.result->summary.steps)}}));
    doc.add(section("slab", "Results (load on the slab)",
                    {uncaptioned(part_of(
                        impact, "Results (load on the slab: transmitted force, docs/model.md)"))}));
    if (finite)
        doc.add(section(
            "finite", "Results (finite cushion: the block feels the slab)",
            {uncaptioned(part_of(
                impact, finite_cushion_results(finite, c.impact_model.block.dimension).caption))}));
    if (const report::Node* ends = find_part(impact, "wave_speed_prediction_interval"))
        doc.add(
            section("interval", std::get<report::Table>(ends->part).caption, {uncaptioned(*ends)}));
    if (cmp && !in.compare->postures.empty())
        doc.add(section(
            "posture", std::get<report::Table>(part_of(*cmp, "postures").part).caption,
            {uncaptioned(part_of(*cmp, "postures")), part_of(*cmp, "Range over the postures")}));
    if (!in.figures.empty()) {
        std::vector<std::string> captions;
        for (std::size_t i = 0; i < in.figures.size(); ++i)
            captions.push_back(fmt::format("Figure {}. {}", i + 1, in.figures[i].caption));
        doc.add(section("figures", "Figures",
                        {report::List{"figures", "", std::move(captions), show::human},
                         report::Paragraph{"The figures are drawn in the HTML report "
                                           "(rockshed report -f html)."}}));
    }
    if (cmp)
        doc.add(section("formulas", "Design formulas side by side",
                        {uncaptioned(part_of(*cmp, "methods")), part_of(*cmp, "formulas"),
                         part_of(*cmp, "notes")}));
    for (std::size_t i = 0; i < in.sections.size(); ++i)
        doc.add(section(fmt::format("section{}", i + 1), in.sections[i].heading,
                        in.sections[i].document.body));
    doc.add(section("assumptions", "Assumptions and limits",
                    {uncaptioned(part_of(impact, "notes")),
                     uncaptioned(report::notes_list(assumptions(c), show::human))}));
    return doc;
}

} // namespace rockshed::report
