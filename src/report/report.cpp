// `rockshed impact`: a case and its model result mapped to a report document.
#include "rockshed/report/report.hpp"

#include "rockshed/core/units.hpp"
#include "rockshed/report/column_table.hpp"
#include "rockshed/report/compare_report.hpp"
#include "rockshed/report/finite_cushion_report.hpp"
#include "rockshed/studies/posture_warnings.hpp"

#include <fmt/format.h>

namespace rockshed::report {

namespace {

using core::Dimension;
using report::Cell;
using report::quantity;
using report::text_column;
namespace show = report::show;
namespace u = units;

bool plane(Dimension d) {
    return d == Dimension::Plane2D;
}

std::string area_unit(Dimension d) {
    return plane(d) ? "m²/m" : "m²";
}

// Lengths of the input echo: millimetre resolution.
std::string m3(double x) {
    return format_number(x, 3, "length");
}

std::string describe_shape(const core::ShapeParameters& p) {
    const auto& e = core::shape_entry(p.kind);
    const std::string k(e.keyword);
    switch (p.kind) {
    case core::ShapeKind::Flat:
        return fmt::format("{}: D = {} m, edge radius {} m", k, m3(p.diameter), m3(p.edge_radius));
    case core::ShapeKind::Cap:
        return fmt::format("{}: D = {} m, R = {} m, h = {} m", k, m3(p.diameter), m3(p.cap_radius),
                           m3(p.cap_height));
    case core::ShapeKind::Hemisphere:
        return fmt::format("{}: D = {} m", k, m3(p.diameter));
    case core::ShapeKind::Cone:
        return fmt::format("{}: D = {} m, apex angle {}°", k, m3(p.diameter),
                           format_number(u::rad_to_deg(p.apex_angle), 1, "apex angle"));
    case core::ShapeKind::Profile:
        return fmt::format("{}: {} points, largest radius {} m", k, p.points.size(),
                           m3(p.points.empty() ? 0.0 : p.points.back().radius));
    }
    return k;
}

std::string describe_wave_speed(const input::Case& c) {
    const auto& w = c.wave_speed;
    std::string vs =
        fmt::format("Vσ = {} m/s ({})", format_number(c.impact_model.wave_speed, 1, "Vσ"),
                    input::keyword(w.kind));
    if (w.kind == input::WaveSpeedKind::Regression)
        vs += fmt::format(" — {} regression on {} = {} %, 95 % prediction [{}, {}] m/s, data {}{}",
                          w.material, input::keyword(w.predictor),
                          format_number(w.predictor_value, 1, "predictor"),
                          format_number(w.prediction_low, 1, "prediction low"),
                          format_number(w.prediction_high, 1, "prediction high"), w.data_file,
                          w.extrapolated ? " (EXTRAPOLATED beyond the data)" : "");
    return vs;
}

// " (Dc = 88.9 % of ρ_max = 1800 kg/m³; Dr = 61.2 % at e = 0.656)", or "".
std::string describe_density_measures(const input::DensityMeasures& dm) {
    std::vector<std::string> parts;
    if (dm.degree_of_compaction)
        parts.push_back(fmt::format("Dc = ρ/ρ_max = {} % with ρ_max = {} kg/m³",
                                    format_number(*dm.degree_of_compaction, 1, "Dc"),
                                    format_number(*dm.max_dry_density, 0, "max dry density")));
    if (dm.relative_density)
        parts.push_back(fmt::format("Dr = {} % at e = {}",
                                    format_number(*dm.relative_density, 1, "Dr"),
                                    format_number(*dm.void_ratio, 3, "void ratio")));
    return parts.empty() ? "" : fmt::format(" ({})", fmt::join(parts, "; "));
}

// ", posture envelope (ρ_rock = 2700 kg/m³): governing posture flat face (by the largest
// F_t of the finite cushion)", or "".
std::string describe_envelope(const input::Case& c) {
    if (!c.envelope)
        return "";
    return fmt::format(", posture envelope (ρ_rock = {} kg/m³): governing posture {} (by {})",
                       format_significant(*c.rock_density, 4),
                       core::posture_entry(c.envelope->governing_posture().posture).name,
                       core::posture_rule_name(c.envelope->rule));
}

std::string describe_solver(const input::Case& c) {
    const auto& s = c.solver;
    std::string solver(core::integrator_entry(s.integrator).keyword);
    if (s.integrator == core::Integrator::Paper)
        solver += fmt::format(", dt = {} ms", format_significant(u::to_ms(s.dt)));
    else
        solver += fmt::format(", rtol = {}", format_significant(s.rtol));
    const std::string gravity = c.impact_model.gravity ? "on" : "off";
    const std::string percent = format_significant(100.0 * s.end_fraction);
    solver +=
        s.end_criterion == core::EndCriterion::Velocity
            ? fmt::format(", gravity {}, first wave ends when v − v_c falls to {} % of v0 − v_c",
                          gravity, percent)
            : fmt::format(", gravity {}, first wave ends at {} % of the peak excess over M g",
                          gravity, percent);
    return solver;
}

// The inputs in SI, as JSON carries them.
report::Record input_fields(const input::Case& c) {
    const auto& m = c.impact_model;
    const auto& w = c.wave_speed;
    report::Record r{"", {}, show::json};
    auto num = [&](const char* key, double v) { r.add(quantity("", "", key, 3), Cell::number(v)); };
    auto text = [&](const char* key, std::string v) {
        r.add(text_column("", key), Cell::text(std::move(v)));
    };
    auto flag = [&](const char* key, bool v) { r.add(text_column("", key), Cell::flag(v)); };
    text("shape", std::string(core::shape_entry(c.shape.kind).keyword));
    num("mass_kg", m.mass);
    num("impact_velocity_m_s", m.impact_velocity);
    if (c.fall_height)
        num("fall_height_m", *c.fall_height);
    num("density_kg_m3", m.density);
    const auto& dm = c.density_measures;
    if (dm.max_dry_density)
        num("max_dry_density_kg_m3", *dm.max_dry_density);
    if (dm.degree_of_compaction)
        num("degree_of_compaction_percent", *dm.degree_of_compaction);
    if (dm.void_ratio)
        num("void_ratio", *dm.void_ratio);
    if (dm.relative_density)
        num("relative_density_percent", *dm.relative_density);
    num("wave_speed_m_s", m.wave_speed);
    text("wave_speed_source", std::string(input::keyword(w.kind)));
    if (w.kind == input::WaveSpeedKind::Regression) {
        text("wave_speed_data", w.data_file);
        text("wave_speed_material", w.material);
        text("wave_speed_predictor", std::string(input::keyword(w.predictor)));
        num("wave_speed_predictor_value_percent", w.predictor_value);
        text("wave_speed_predictor_origin", std::string(input::keyword(w.predictor_origin)));
        num("wave_speed_prediction_low_m_s", w.prediction_low);
        num("wave_speed_prediction_high_m_s", w.prediction_high);
        flag("wave_speed_extrapolated", w.extrapolated);
    }
    num("thickness_m", m.thickness);
    text("material", std::string(input::keyword(c.material)));
    flag("gravity", m.gravity);
    text("integrator", std::string(core::integrator_entry(c.solver.integrator).keyword));
    if (c.solver.integrator == core::Integrator::Paper)
        num("dt_s", c.solver.dt);
    else
        num("rtol", c.solver.rtol);
    num("end_fraction", c.solver.end_fraction);
    text("end_criterion",
         c.solver.end_criterion == core::EndCriterion::Velocity ? "velocity" : "force");
    return r;
}

} // namespace

std::vector<InputRow> input_rows(const input::Case& c) {
    const auto& m = c.impact_model;
    std::vector<InputRow> rows;
    rows.push_back({"block", fmt::format("{}; M = {} t{}{}", describe_shape(c.shape),
                                         format_number(u::to_t(m.mass), 3, "mass"),
                                         plane(m.block.dimension) ? " per metre of depth" : "",
                                         describe_envelope(c))});
    rows.push_back({"dimension", dimension_phrase(m.block.dimension)});
    const std::string v0 = format_number(m.impact_velocity, 3, "impact velocity");
    rows.push_back({"impact", c.fall_height ? fmt::format("v0 = {} m/s (free fall from H = {} m)",
                                                          v0, m3(*c.fall_height))
                                            : fmt::format("v0 = {} m/s", v0)});
    rows.push_back(
        {"cushion",
         fmt::format("ρ = {} kg/m³{}, {}, T = {} m, material {}",
                     format_number(m.density, Precision::significant(6), "density"),
                     describe_density_measures(c.density_measures), describe_wave_speed(c),
                     m3(m.thickness), input::keyword(c.material))});
    rows.push_back({"solver", describe_solver(c)});
    return rows;
}

report::Table input_echo(const input::Case& c) {
    report::Table t{"", "", {text_column("input", ""), text_column("value", "")},
                    {}, {}, show::human};
    for (const auto& row : input_rows(c))
        t.add_row({Cell::text(row.label), Cell::text(row.text)});
    return t;
}

report::Table given_with_units_table(const std::vector<input::GivenQuantity>& given) {
    using G = input::GivenQuantity;
    report::ColumnTable<G> cols;
    cols.text(text_column("key", "key"), [](const G& g) { return g.key; })
        .text(text_column("as given", "given"), [](const G& g) { return "\"" + g.text + "\""; })
        .number({"value", "", "value", Precision::significant(6)},
                [](const G& g) { return g.value; })
        .text(text_column("unit", "unit"), [](const G& g) { return g.unit; });
    return cols.table(
        {"given_with_units", "Given with units", {}, {}, {}, show::human | show::json}, given);
}

std::vector<std::string>
case_and_run_warnings(const input::Case& c, const core::ImpactSummary& s,
                      const std::optional<core::TransmissionResult>& slab,
                      const std::optional<core::FiniteCushionResult>& finite) {
    std::vector<std::string> w = c.warnings;
    w.insert(w.end(), s.warnings.begin(), s.warnings.end());
    if (slab)
        w.insert(w.end(), slab->warnings.begin(), slab->warnings.end());
    if (finite)
        w.insert(w.end(), finite->warnings.begin(), finite->warnings.end());
    for (std::string& p : posture_warnings(c))
        w.push_back(std::move(p));
    return w;
}

std::vector<std::string> posture_warnings(const input::Case& c) {
    return c.envelope ? studies::other_posture_warnings(*c.envelope) : std::vector<std::string>{};
}

std::string dimension_phrase(Dimension dim) {
    return plane(dim) ? "2D plane strain, per metre of depth" : "3D axisymmetric";
}

std::string dimension_keyword(Dimension dim) {
    return plane(dim) ? "2d" : "3d";
}

std::string force_unit(Dimension dim) {
    return plane(dim) ? "kN/m" : "kN";
}

report::Record impact_results(const core::ImpactSummary& s, Dimension dim) {
    const std::string fu = force_unit(dim);
    const std::string au = area_unit(dim);
    const std::string iu = plane(dim) ? "kN·s/m" : "kN·s";
    report::Record r{"Results (first wave)", {}, show::all};
    auto add = [&](const char* key, const char* label, double si, const std::string& unit,
                   int decimals, report::Conversion to = nullptr) {
        r.add(quantity(label, unit, key, decimals, to), Cell::number(si));
    };
    add("peak_force_N", "peak impact force", s.peak_force, fu, 1, u::to_kN);
    add("time_to_peak_s", "time to peak", s.time_to_peak, "ms", 3, u::to_ms);
    add("penetration_at_peak_m", "penetration at peak", s.penetration_at_peak, "m", 4);
    add("stress_at_peak_Pa", "dynamic stress at peak (ρ Vσ v)", s.stress_at_peak, "kPa", 1,
        u::to_kPa);
    add("contact_area_at_peak_m2", "contact area A at peak", s.contact_area_at_peak, au, 4);
    add("projected_area_at_peak_m2", "projected area A' at peak", s.projected_area_at_peak, au, 4);
    add("contact_angle_at_peak_deg", "contact angle at peak",
        u::rad_to_deg(s.contact_angle_at_peak), "deg", 2);
    add("first_wave_duration_s", "first-wave duration", s.first_wave_duration, "ms", 3, u::to_ms);
    add("impulse_Ns", "impulse of the first wave", s.impulse, iu, 3, u::to_kNs);
    add("max_penetration_m", "penetration at the end of the wave", s.penetration_at_end, "m", 4);
    add("velocity_at_end_m_s", "velocity at the end of the wave", s.velocity_at_end, "m/s", 4);
    add("impact_velocity_m_s", "impact velocity", s.impact_velocity, "m/s", 3);
    add("creep_velocity_m_s", "creep velocity M g/(ρ Vσ A'max)", s.creep_velocity, "m/s", 5);
    add("time_constant_s", "time constant M/(ρ Vσ A'max)", s.time_constant, "ms", 4, u::to_ms);
    return r;
}

std::string slab_load_status(const std::optional<core::TransmissionResult>& slab) {
    return !slab          ? "not run (needs: cushion.thickness)"
           : !slab->valid ? "invalid (the block reaches the slab)"
                          : "ok";
}

std::string slab_load_regime(const std::optional<core::TransmissionResult>& slab) {
    return !slab                ? "not computed (needs: cushion.thickness)"
           : !slab->valid       ? "invalid (the block reaches the slab)"
           : slab->extrapolated ? "extrapolated (outside the calibrated range)"
                                : "within the calibrated range";
}

report::Record slab_results(const std::optional<core::TransmissionResult>& slab, Dimension dim) {
    const std::string fu = force_unit(dim);
    report::Record r{"Results (load on the slab: transmitted force, docs/model.md)", {}, show::all};
    const bool ok = slab && slab->valid;
    auto add = [&](const char* key, const char* label, bool has, double si, const std::string& unit,
                   int decimals, report::Conversion to = nullptr) {
        report::Column col = quantity(label, unit, key, decimals, to);
        col.null_if_absent = true;
        r.add(col, has ? Cell::number(si) : Cell());
    };
    const core::TransmissionResult t = slab ? *slab : core::TransmissionResult{};
    add("peak_transmitted_force_N", "peak transmitted force F_t", ok, t.peak_transmitted_force, fu,
        1, u::to_kN);
    add("time_to_peak_transmitted_s", "time to peak F_t", ok, t.time_to_peak_transmitted, "ms", 3,
        u::to_ms);
    add("transmitted_to_impact_ratio", "F_t / F_f (first-wave peak)", ok,
        t.transmitted_to_impact_ratio, "", 3);
    add("load_spread_half_width_m",
        plane(dim) ? "half-width holding 90 % of F_t" : "radius holding 90 % of F_t", ok,
        t.spread.half_width_90, "m", 3);
    add("load_spread_half_width_50_m",
        plane(dim) ? "half-width holding 50 % of F_t" : "radius holding 50 % of F_t", ok,
        t.spread.half_width_50, "m", 3);
    add("slab_axis_pressure_Pa", "pressure on the slab under the impact", ok,
        t.spread.axis_pressure, "kPa", 1, u::to_kPa);
    add("second_wave_time_s", "second wave on the block: time", ok && t.second_wave_found,
        t.second_wave_time, "ms", 3, u::to_ms);
    add("second_wave_peak_force_N", "second wave on the block: peak", ok && t.second_wave_found,
        t.second_wave_peak_force, fu, 1, u::to_kN);
    add("travel_time_s", "travel time through the cushion T/(k_c Vσ)", slab.has_value(),
        t.travel_time, "ms", 3, u::to_ms);
    add("pulse_ratio", "pulse ratio Π = t_pulse/(2T/Vσ)", slab.has_value(), t.pulse_ratio, "", 3);
    r.add(text_column("load on the slab", "slab_load_status"), Cell::text(slab_load_status(slab)));
    return r;
}

report::Table wave_speed_interval_table(core::Dimension dim, const studies::WaveSpeedEnd& central,
                                        const studies::WaveSpeedEnds& ends) {
    // The three ends, each with its name.
    struct End {
        const char* name;
        const studies::WaveSpeedEnd* end;
    };
    report::Column ft =
        quantity("load on the slab F_t", force_unit(dim), "peak_transmitted_force_N", 1, u::to_kN);
    ft.null_if_absent = true;
    report::ColumnTable<End> cols;
    cols.text(text_column("end of the interval", "end"), [](const End& e) { return e.name; })
        .number(quantity("Vσ", "m/s", "wave_speed_m_s", 1),
                [](const End& e) { return e.end->wave_speed; })
        .number(quantity("peak impact force F_f", force_unit(dim), "peak_force_N", 1, u::to_kN),
                [](const End& e) { return e.end->peak_force; })
        .number(ft, [](const End& e) { return e.end->transmitted_force; })
        .number(quantity("penetration at the end of the wave", "m", "max_penetration_m", 4),
                [](const End& e) { return e.end->penetration; });
    return cols.table(
        {"wave_speed_prediction_interval",
         "Results at the ends of Vσ's 95 % prediction interval (the regression)",
         {},
         {},
         {},
         show::human | show::json},
        std::vector<End>{{"low", &ends.low}, {"central", &central}, {"high", &ends.high}});
}

studies::WaveSpeedEnd central_values(const core::ImpactModel& m, const core::ImpactSummary& s,
                                     const std::optional<core::TransmissionResult>& slab) {
    studies::WaveSpeedEnd e{m.wave_speed, s.peak_force, s.penetration_at_end, std::nullopt};
    if (slab && slab->valid)
        e.transmitted_force = slab->peak_transmitted_force;
    return e;
}

report::Document impact_document(const input::Case& c, const core::ImpactResult& r,
                                 const std::string& version,
                                 const std::optional<core::TransmissionResult>& slab,
                                 const std::optional<studies::WaveSpeedEnds>& ends,
                                 const std::optional<core::FiniteCushionResult>& finite) {
    const auto& s = r.summary;
    const Dimension dim = c.impact_model.block.dimension;
    report::Document doc;
    doc.title = "Impact force on the block (seed paper Sect. 5.1 model)";
    doc.meta = {"rockshed " + version, "case: " + c.file + (c.title.empty() ? "" : " — " + c.title),
                plane(dim) ? "2D plane strain: forces and areas are per metre of depth"
                           : "3D axisymmetric block"};
    report::Record head{"", {}, show::machine};
    head.add(text_column("", "rockshed_version", show::json), Cell::text(version))
        .add(text_column("", "model", show::json),
             Cell::text("seed paper Sect. 5.1: sigma = rho*Vsigma*v, F = sigma*A'(S)"))
        .add(text_column("", "case"), Cell::text(c.file))
        .add(text_column("", "title", show::json), Cell::text(c.title))
        .add(text_column("", "dimension"), Cell::text(dimension_keyword(dim)))
        .add(text_column("", "per_metre_depth", show::json), Cell::flag(plane(dim)));
    doc.add(head);
    report::Object inputs{"inputs", "Inputs", {input_fields(c), input_echo(c)}, show::all};
    if (!c.given_with_units.empty())
        inputs.parts.push_back(given_with_units_table(c.given_with_units));
    doc.add(std::move(inputs));
    doc.add(impact_results(s, dim));
    doc.add(slab_results(slab, dim));
    if (finite)
        doc.add(finite_cushion_results(finite, dim));
    if (c.envelope)
        doc.add(postures_table(posture_rows(c), c.impact_model.mass, *c.rock_density));
    std::vector<std::string> warnings = case_and_run_warnings(c, s, slab, finite), notes = s.notes;
    // The model's wave runs ahead of the block only while Vσ > v0 (docs/studies.md).
    if (c.wave_speed.kind == input::WaveSpeedKind::Regression && ends)
        doc.add(wave_speed_interval_table(dim, central_values(c.impact_model, s, slab), *ends));
    else if (c.wave_speed.kind == input::WaveSpeedKind::Regression &&
             !(c.wave_speed.prediction_low > s.impact_velocity))
        notes.push_back(fmt::format(
            "no results at the ends of Vσ's prediction interval: its low end {} m/s is not above "
            "v0 = {} m/s, where the model's stress wave cannot run ahead of the block",
            format_number(c.wave_speed.prediction_low, 1, "prediction low"),
            format_number(s.impact_velocity, 1, "impact velocity")));
    report::Record tail{"", {}, show::machine};
    tail.add(text_column("", "steps"), Cell::integer(static_cast<long long>(s.steps)))
        .add(text_column("", "rejected_steps", show::json),
             Cell::integer(static_cast<long long>(s.rejected_steps)))
        .add(text_column("", "first_wave_complete"), Cell::flag(s.first_wave_complete))
        // the CSV row carries the warnings' text (the other formats list them)
        .add(text_column("", "warnings", show::csv),
             Cell::text(fmt::format("{}", fmt::join(warnings, "; "))));
    doc.add(tail);
    if (std::string n =
            slab_models_note(slab, finite, s.penetration_at_end, c.impact_model.thickness, dim);
        !n.empty())
        notes.insert(notes.begin(), std::move(n)); // the first a reader sees
    if (slab) {
        if (slab->valid && !slab->second_wave_found)
            notes.push_back("second wave on the block: none rises by 10 % of the peak after the "
                            "first trough (the DEM's rule, docs/dem.md)");
    } else
        notes.push_back("load on the slab: not computed (needs: cushion.thickness, the cushion "
                        "thickness T)");
    doc.add(report::warnings_list(warnings));
    doc.add(report::notes_list(notes));
    return doc;
}

std::string impact_report(const input::Case& c, const core::ImpactResult& r, ReportFormat format,
                          const std::string& version,
                          const std::optional<core::TransmissionResult>& slab,
                          const std::optional<studies::WaveSpeedEnds>& ends,
                          const std::optional<core::FiniteCushionResult>& finite) {
    return report::render(impact_document(c, r, version, slab, ends, finite), format);
}

std::string waveform_csv(const core::ImpactResult& r,
                         const std::optional<core::TransmissionResult>& slab) {
    const bool coupled = slab && slab->valid && !slab->waveform.empty();
    std::string out = "t_s,penetration_m,velocity_m_s,stress_Pa,contact_area_m2,projected_area_m2,"
                      "contact_angle_deg,force_N";
    out += coupled ? ",block_force_with_return_N,transmitted_force_N\n" : "\n";
    for (const auto& w : r.waveform) {
        out += fmt::format("{},{},{},{},{},{},{},{}", format_exact(w.time, "t"),
                           format_exact(w.penetration, "penetration"),
                           format_exact(w.velocity, "velocity"), format_exact(w.stress, "stress"),
                           format_exact(w.contact_area, "contact area"),
                           format_exact(w.projected_area, "projected area"),
                           format_exact(u::rad_to_deg(w.contact_angle), "contact angle"),
                           format_exact(w.force, "force"));
        if (coupled) {
            const core::TransmissionSample x = core::sample_at(slab->waveform, w.time);
            out += fmt::format(",{},{}", format_exact(x.block_force, "block force"),
                               format_exact(x.transmitted_force, "transmitted force"));
        }
        out += "\n";
    }
    if (coupled) {
        // After the first wave: the coupled run alone, every step, first-wave columns empty.
        const double end = r.waveform.empty() ? 0.0 : r.waveform.back().time;
        for (const auto& w : slab->waveform)
            if (w.time > end)
                out += fmt::format("{},,,,,,,,{},{}\n", format_exact(w.time, "t"),
                                   format_exact(w.block_force, "block force"),
                                   format_exact(w.transmitted_force, "transmitted force"));
    }
    return out;
}

} // namespace rockshed::report
