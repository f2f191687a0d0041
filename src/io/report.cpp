#include "rockshed/io/report.hpp"

#include "rockshed/core/units.hpp"
#include "rockshed/io/json_writer.hpp"
#include "rockshed/io/output_file.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace rockshed::io {

namespace {

using core::Dimension;
namespace u = units;

bool plane(Dimension d) { return d == Dimension::Plane2D; }

std::string area_unit(Dimension d) { return plane(d) ? "m²/m" : "m²"; }

std::string describe_shape(const core::ShapeParameters& p) {
    const auto& e = core::shape_entry(p.kind);
    switch (p.kind) {
    case core::ShapeKind::Flat:
        return fmt::format("{}: D = {:.3f} m, edge radius {:.3f} m", e.keyword, p.diameter, p.edge_radius);
    case core::ShapeKind::Cap:
        return fmt::format("{}: D = {:.3f} m, R = {:.3f} m, h = {:.3f} m", e.keyword, p.diameter,
                           p.cap_radius, p.cap_height);
    case core::ShapeKind::Hemisphere: return fmt::format("{}: D = {:.3f} m", e.keyword, p.diameter);
    case core::ShapeKind::Cone:
        return fmt::format("{}: D = {:.3f} m, apex angle {:.1f}°", e.keyword, p.diameter,
                           u::rad_to_deg(p.apex_angle));
    case core::ShapeKind::Profile:
        return fmt::format("{}: {} points, largest radius {:.3f} m", e.keyword, p.points.size(),
                           p.points.empty() ? 0.0 : p.points.back().radius);
    }
    return std::string(e.keyword);
}

} // namespace

std::vector<InputRow> input_rows(const Case& c) {
    const auto& m = c.model;
    std::vector<InputRow> rows;
    rows.push_back({"block", fmt::format("{}; M = {:.3f} t{}", describe_shape(c.shape), u::to_t(m.mass),
                                         plane(m.block.dimension) ? " per metre of depth" : "")});
    rows.push_back({"dimension", dimension_phrase(m.block.dimension)});
    rows.push_back({"impact", c.fall_height ? fmt::format("v0 = {:.3f} m/s (free fall from H = {:.3f} m)",
                                                          m.impact_velocity, *c.fall_height)
                                            : fmt::format("v0 = {:.3f} m/s", m.impact_velocity)});
    std::string vs = fmt::format("Vσ = {:.1f} m/s ({})", m.wave_speed, c.wave_speed.kind);
    if (c.wave_speed.kind == "regression")
        vs += fmt::format(" — {} regression on {} = {:.1f} %, 95 % prediction [{:.1f}, {:.1f}] m/s, data {}{}",
                          c.wave_speed.material, c.wave_speed.predictor, c.wave_speed.predictor_value,
                          c.wave_speed.prediction_low, c.wave_speed.prediction_high, c.wave_speed.data_file,
                          c.wave_speed.extrapolated ? " (EXTRAPOLATED beyond the data)" : "");
    rows.push_back({"cushion", fmt::format("ρ = {:.0f} kg/m³, {}, T = {:.3f} m, material {}", m.density, vs,
                                           m.thickness, c.material)});
    const auto& s = c.solver;
    const auto& integ = core::integrator_entry(s.integrator);
    std::string solver = std::string(integ.keyword);
    if (s.integrator == core::Integrator::Paper) solver += fmt::format(", dt = {} ms", u::to_ms(s.dt));
    else solver += fmt::format(", rtol = {:g}", s.rtol);
    solver += s.end_criterion == core::EndCriterion::Velocity
                  ? fmt::format(", gravity {}, first wave ends when v − v_c falls to {:g} % of v0 − v_c",
                                m.gravity ? "on" : "off", 100.0 * s.end_fraction)
                  : fmt::format(", gravity {}, first wave ends at {:g} % of the peak excess over M g",
                                m.gravity ? "on" : "off", 100.0 * s.end_fraction);
    rows.push_back({"solver", solver});
    return rows;
}

namespace {

std::string md_escape(const std::string& s) {
    std::string out;
    for (char ch : s) {
        if (ch == '|') out += "\\|";
        else out += ch;
    }
    return out;
}

std::string text_report(const Case& c, const core::ImpactResult& r, const std::string& version) {
    const auto& s = r.summary;
    const Dimension dim = c.model.block.dimension;
    std::string out = fmt::format("rockshed {} — impact force on the block (seed paper Sect. 5.1 model)\n", version);
    out += fmt::format("case: {}{}\n", c.file, c.title.empty() ? "" : " — " + c.title);
    out += fmt::format("{}\n\nInputs\n", plane(dim) ? "2D plane strain: forces and areas are per metre of depth"
                                                    : "3D axisymmetric block");
    for (const auto& row : input_rows(c)) out += fmt::format("  {:<10} {}\n", row.label, row.text);
    out += "\nResults (first wave)\n";
    for (const auto& row : impact_rows(s, dim))
        out += fmt::format("  {:<34} {:>14.{}f} {}\n", row.label, row.eng_value, row.decimals, row.eng_unit);
    if (!s.warnings.empty()) {
        out += "\nWarnings\n";
        for (const auto& w : s.warnings) out += "  ! " + w + "\n";
    }
    out += "\nNotes\n";
    for (const auto& n : s.notes) out += "  - " + n + "\n";
    return out;
}

std::string markdown_report(const Case& c, const core::ImpactResult& r, const std::string& version) {
    const auto& s = r.summary;
    const Dimension dim = c.model.block.dimension;
    std::string out = fmt::format("## Impact force on the block — {}\n\n", md_escape(c.title.empty() ? c.file : c.title));
    out += fmt::format("rockshed {}, seed paper Sect. 5.1 model; case `{}`; {}.\n\n", version, c.file,
                       dimension_phrase(dim));
    out += "| input | value |\n|---|---|\n";
    for (const auto& row : input_rows(c)) out += fmt::format("| {} | {} |\n", row.label, md_escape(row.text));
    out += "\n| result (first wave) | value | unit |\n|---|---:|---|\n";
    for (const auto& row : impact_rows(s, dim))
        out += fmt::format("| {} | {:.{}f} | {} |\n", row.label, row.eng_value, row.decimals, row.eng_unit);
    if (!s.warnings.empty()) {
        out += "\n**Warnings**\n\n";
        for (const auto& w : s.warnings) out += "- " + md_escape(w) + "\n";
    }
    out += "\n**Notes**\n\n";
    for (const auto& n : s.notes) out += "- " + md_escape(n) + "\n";
    return out;
}

std::string csv_report(const Case& c, const core::ImpactResult& r) {
    const auto rows = impact_rows(r.summary, c.model.block.dimension);
    std::string head = "case,dimension", line = fmt::format("{},{}", c.file, plane(c.model.block.dimension) ? "2d" : "3d");
    for (const auto& row : rows) {
        head += "," + row.key;
        line += fmt::format(",{}", finite_or_throw(row.si_value, row.key.c_str()));
    }
    head += ",steps,first_wave_complete,warnings";
    line += fmt::format(",{},{},{}", r.summary.steps, r.summary.first_wave_complete ? "true" : "false",
                        r.summary.warnings.size());
    return head + "\n" + line + "\n";
}

std::string json_report(const Case& c, const core::ImpactResult& r, const std::string& version) {
    const auto& s = r.summary;
    const auto& m = c.model;
    const Dimension dim = m.block.dimension;
    JsonWriter j;
    j.begin_object();
    j.field("rockshed_version", version);
    j.field("model", "seed paper Sect. 5.1: sigma = rho*Vsigma*v, F = sigma*A'(S)");
    j.field("case", c.file);
    j.field("title", c.title);
    j.field("dimension", plane(dim) ? "2d" : "3d");
    j.field("per_metre_depth", plane(dim));
    j.key("inputs").begin_object();
    j.field("shape", std::string(core::shape_entry(c.shape.kind).keyword));
    j.field("mass_kg", m.mass);
    j.field("impact_velocity_m_s", m.impact_velocity);
    if (c.fall_height) j.field("fall_height_m", *c.fall_height);
    j.field("density_kg_m3", m.density);
    j.field("wave_speed_m_s", m.wave_speed);
    j.field("wave_speed_source", c.wave_speed.kind);
    if (c.wave_speed.kind == "regression") {
        j.field("wave_speed_data", c.wave_speed.data_file);
        j.field("wave_speed_material", c.wave_speed.material);
        j.field("wave_speed_predictor", c.wave_speed.predictor);
        j.field("wave_speed_predictor_value_percent", c.wave_speed.predictor_value);
        j.field("wave_speed_prediction_low_m_s", c.wave_speed.prediction_low);
        j.field("wave_speed_prediction_high_m_s", c.wave_speed.prediction_high);
        j.field("wave_speed_extrapolated", c.wave_speed.extrapolated);
    }
    j.field("thickness_m", m.thickness);
    j.field("material", c.material);
    j.field("gravity", m.gravity);
    j.field("integrator", std::string(core::integrator_entry(c.solver.integrator).keyword));
    if (c.solver.integrator == core::Integrator::Paper) j.field("dt_s", c.solver.dt);
    else j.field("rtol", c.solver.rtol);
    j.field("end_fraction", c.solver.end_fraction);
    j.field("end_criterion", c.solver.end_criterion == core::EndCriterion::Velocity ? "velocity" : "force");
    j.end_object();
    for (const auto& row : impact_rows(s, dim)) j.field(row.key, row.si_value);
    j.field("steps", s.steps);
    j.field("rejected_steps", s.rejected_steps);
    j.field("first_wave_complete", s.first_wave_complete);
    j.string_array("warnings", s.warnings);
    j.string_array("notes", s.notes);
    j.end_object();
    return j.str();
}

} // namespace

ReportFormat parse_report_format(const std::string& name) {
    if (name == "text") return ReportFormat::Text;
    if (name == "markdown") return ReportFormat::Markdown;
    if (name == "csv") return ReportFormat::Csv;
    if (name == "json") return ReportFormat::Json;
    throw std::invalid_argument("unknown report format \"" + name + "\" (text, markdown, csv, json)");
}

std::string dimension_phrase(Dimension dim) {
    return plane(dim) ? "2D plane strain, per metre of depth" : "3D axisymmetric";
}

std::string force_unit(Dimension dim) { return plane(dim) ? "kN/m" : "kN"; }

std::vector<ResultRow> impact_rows(const core::ImpactSummary& s, Dimension dim) {
    const std::string fu = force_unit(dim);
    const std::string au = area_unit(dim);
    const std::string iu = plane(dim) ? "kN·s/m" : "kN·s";
    std::vector<ResultRow> rows{
        {"peak_force_N", "peak impact force", s.peak_force, u::to_kN(s.peak_force), fu, 1},
        {"time_to_peak_s", "time to peak", s.time_to_peak, u::to_ms(s.time_to_peak), "ms", 3},
        {"penetration_at_peak_m", "penetration at peak", s.penetration_at_peak, s.penetration_at_peak, "m", 4},
        {"stress_at_peak_Pa", "dynamic stress at peak (ρ Vσ v)", s.stress_at_peak, u::to_kPa(s.stress_at_peak), "kPa", 1},
        {"contact_area_at_peak_m2", "contact area A at peak", s.contact_area_at_peak, s.contact_area_at_peak, au, 4},
        {"projected_area_at_peak_m2", "projected area A' at peak", s.projected_area_at_peak, s.projected_area_at_peak, au, 4},
        {"contact_angle_at_peak_deg", "contact angle at peak", u::rad_to_deg(s.contact_angle_at_peak), u::rad_to_deg(s.contact_angle_at_peak), "deg", 2},
        {"first_wave_duration_s", "first-wave duration", s.first_wave_duration, u::to_ms(s.first_wave_duration), "ms", 3},
        {"impulse_Ns", "impulse of the first wave", s.impulse, u::to_kNs(s.impulse), iu, 3},
        {"max_penetration_m", "penetration at the end of the wave", s.penetration_at_end, s.penetration_at_end, "m", 4},
        {"velocity_at_end_m_s", "velocity at the end of the wave", s.velocity_at_end, s.velocity_at_end, "m/s", 4},
        {"impact_velocity_m_s", "impact velocity", s.impact_velocity, s.impact_velocity, "m/s", 3},
        {"creep_velocity_m_s", "creep velocity M g/(ρ Vσ A'max)", s.creep_velocity, s.creep_velocity, "m/s", 5},
        {"time_constant_s", "time constant M/(ρ Vσ A'max)", s.time_constant, u::to_ms(s.time_constant), "ms", 4},
    };
    return rows;
}

std::string impact_report(const Case& c, const core::ImpactResult& r, ReportFormat format,
                          const std::string& version) {
    for (const auto& row : impact_rows(r.summary, c.model.block.dimension))
        finite_or_throw(row.si_value, row.key.c_str());
    switch (format) {
    case ReportFormat::Text: return text_report(c, r, version);
    case ReportFormat::Markdown: return markdown_report(c, r, version);
    case ReportFormat::Csv: return csv_report(c, r);
    case ReportFormat::Json: return json_report(c, r, version);
    }
    throw std::logic_error("unknown report format");
}

std::string waveform_csv(const core::ImpactResult& r) {
    std::string out = "t_s,penetration_m,velocity_m_s,stress_Pa,contact_area_m2,projected_area_m2,contact_angle_deg,force_N\n";
    for (const auto& w : r.waveform) {
        out += fmt::format("{},{},{},{},{},{},{},{}\n", finite_or_throw(w.time, "t"),
                           finite_or_throw(w.penetration, "penetration"), finite_or_throw(w.velocity, "velocity"),
                           finite_or_throw(w.stress, "stress"), finite_or_throw(w.contact_area, "contact area"),
                           finite_or_throw(w.projected_area, "projected area"),
                           u::rad_to_deg(w.contact_angle), finite_or_throw(w.force, "force"));
    }
    return out;
}

} // namespace rockshed::io
