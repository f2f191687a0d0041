#pragma once
// Hand-built inputs of the report tests: a case, a model result, DEM results and study
// rows with chosen numbers, so that each test knows the text it must find (no case
// file, no DEM run).
#include "rockshed/core/geometry.hpp"
#include "rockshed/core/impact_model.hpp"
#include "rockshed/input/case.hpp"
#include "rockshed/input/case_file.hpp"
#include "rockshed/input/dem_run.hpp"
#include "rockshed/report/compare_report.hpp"
#include "rockshed/studies/batch.hpp"

#include <cmath>
#include <memory>
#include <string>

namespace rockshed::test {

inline bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

/// A natural block of V = 1 m³ (2700 kg of granite), posture envelope, 20 m/s onto 2.5 m of
/// gravel: the flat face governs; the sphere's D/T = (6/π)^(1/3)/2.5 = 0.4963 is below
/// the validated 0.5, so its two slab models warn (test_posture_warnings.cpp).
inline input::Case envelope_case_warned() {
    return *input::read_case_string("[block]\nmass = 2700.0\ndimension = \"3d\"\nposture = "
                                    "\"envelope\"\nrock_density = 2700.0\n[impact]\nvelocity = "
                                    "20.0\n[cushion]\ndensity = 1700.0\nthickness = 2.5\n"
                                    "wave_speed = 350.0\n",
                                    {.model = true}, "n.toml")
                .model;
}
/// The non-governing sphere's finite-cushion warning of envelope_case_warned(), as labelled.
inline const std::string sphere_finite_warning =
    "posture sphere (hemisphere, D = 1.241 m), not governing, the finite cushion: finite cushion "
    "extrapolated: D/T = 0.4963 is outside [0.5, 4]";

/// A comparison on a 3D block: the model, two formulas that ran, one that needs an input.
inline report::CompareReport compare_3d() {
    using report::CompareRow;
    report::CompareReport r;
    r.case_file = "c.toml";
    r.dimension = core::Dimension::Axisymmetric3D;
    r.rows = {CompareRow{"seed paper model (3D axisymmetric)",
                         "model",
                         true,
                         425600.0,
                         std::nullopt,
                         0.154,
                         report::MethodConfidence::AnalyticalModel,
                         {{"m", 2000.0, "kg", "[block] mass"}},
                         {},
                         {"first wave only"}},
              CompareRow{"Japan Road Association manual",
                         "japan-manual",
                         true,
                         368300.0,
                         std::nullopt,
                         std::nullopt,
                         report::MethodConfidence::Checked,
                         {{"λ", 1.0e6, "Pa", "[codes] lame_constant"}},
                         {},
                         {}},
              CompareRow{"Labiouse",
                         "labiouse-1996",
                         true,
                         9.38e5,
                         std::nullopt,
                         std::nullopt,
                         report::MethodConfidence::Checked,
                         {{"M_E", 1.0e7, "Pa", "[codes] plate_load_modulus"}},
                         {},
                         {}},
              CompareRow{"General Hertz contact",
                         "hertz",
                         false,
                         std::nullopt,
                         std::nullopt,
                         std::nullopt,
                         report::MethodConfidence::Checked,
                         {},
                         {"E* ([codes] contact_modulus)"},
                         {}}};
    r.notes = {"the formulas give the force on the block"};
    return r;
}

/// A flat block of 1 m, 2000 kg/m at 28 m/s on the paper's loose cushion (2D), or the
/// same block in 3D.
inline input::Case flat_case(core::Dimension dim = core::Dimension::Plane2D) {
    input::Case c;
    c.file = "cases/flat.toml";
    c.title = "Flat block";
    c.shape.kind = core::ShapeKind::Flat;
    c.shape.diameter = 1.0;
    c.impact_model.block = {core::make_profile(c.shape), dim};
    c.impact_model.mass = 2000.0;
    c.impact_model.impact_velocity = 28.0;
    c.impact_model.density = 2145.0;
    c.impact_model.wave_speed = 98.3;
    c.impact_model.thickness = 0.9;
    c.material = input::CushionMaterial::Sand;
    c.wave_speed.value = 98.3;
    return c;
}

/// A case of a batch as io reads it: the flat case under the file name `name`.
inline std::shared_ptr<const studies::BatchCase> batch_case(std::string name, core::Dimension dim) {
    const input::Case c = flat_case(dim);
    studies::BatchCase b;
    b.name = std::move(name);
    b.title = c.title;
    b.shape = c.shape;
    b.model = c.impact_model;
    b.solver = c.solver;
    return std::make_shared<const studies::BatchCase>(std::move(b));
}

/// A model result with round numbers: every displayed value is known.
inline core::ImpactResult model_result() {
    core::ImpactResult r;
    auto& s = r.summary;
    s.peak_force = 3707120.94;  // 3707.1 kN/m
    s.time_to_peak = 0.0045338; // 4.534 ms
    s.penetration_at_peak = 0.11411;
    s.stress_at_peak = 4501482.3; // 4501.5 kPa
    s.contact_area_at_peak = 0.8651;
    s.projected_area_at_peak = 0.8235;
    s.contact_angle_at_peak = 0.5; // rad: 28.65 deg
    s.first_wave_duration = 0.050332;
    s.impulse = 56470.4; // 56.470 kN·s/m
    s.penetration_at_end = 0.3235;
    s.velocity_at_end = 0.2679;
    s.impact_velocity = 28.0;
    s.creep_velocity = 0.09302;
    s.time_constant = 0.0094853;
    s.steps = 47;
    s.first_wave_complete = true;
    s.notes = {"first (main) wave only: no static bearing, no reflected wave"};
    r.waveform = {{0.0, 0.0, 28.0, 0.0, 0.0, 0.0, 0.0, 0.0},
                  {0.001, 0.028, 27.9, 1.2e6, 0.5, 0.4, 0.25, 4.8e5}};
    return r;
}

/// A DEM case of the flat block with the paper's output settings (0.5 ms samples, 1 ms
/// moving average, arrival at static + 1 kN/m).
inline input::DemRunCase dem_case() {
    input::DemRunCase c;
    c.model = flat_case();
    c.scene.velocity = 28.0;
    c.choices = {"cushion width W = 5 m from [dem.packing] (5.00 D)"};
    return c;
}

inline dem::DemRunResult dem_result() {
    dem::DemRunResult r;
    r.scene.block_width = 1.0;
    r.scene.density = 2147.1;
    r.scene.void_ratio = 0.2342;
    r.scene.time_step = 2e-5;
    r.scene.stable_time_step = 7.88e-5;
    r.scene.steps_per_sample = 25;
    auto& m = r.summary;
    m.peak_impact_force = 3387697.5; // 3387.7 kN/m
    m.time_to_peak = 0.006;
    m.peak_transmitted_force = 5970472.5;
    m.arrival_time = 0.0028575;
    m.wave_speed_arrival = 326.26;
    m.wave_speed_loading = 85.32;
    m.max_penetration = 0.2858;
    m.duration = 0.04052;
    m.steps = 2026;
    m.end_reason = "the block left the cushion";
    r.samples = {{0.0005, 1.0e5, 0.9e5, 9.4e4, 9.4e4, 0.0, 0.0, 0.01, 27.9, 2.0e5, 0.1}};
    return r;
}

} // namespace rockshed::test
