// The finite-cushion model (core/finite_cushion.hpp) against the DEM thickness studies:
// the 2D embedded-DEM study (docs/slab/scenes.csv) and the 3D LAMMPS study
// (docs/slab3d/scenes.csv). Calibrates each dimension's constants and writes the
// validation tables of docs/model.md ("The finite cushion").
//
//   finite_cushion_fit [--scenes2d CSV] [--scenes3d CSV] [--fit] [--out FILE.md]
//
// The model's peaks are read like the DEM's (seed paper Sect. 2.3): means over 0.5 ms
// intervals, a centred 1 ms moving average, the largest of those samples.
#include "rockshed/core/finite_cushion.hpp"
#include "rockshed/core/statistics.hpp"
#include "rockshed/core/transmitted_force.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/files/output_file.hpp"
#include "rockshed/studies/slab_study.hpp"

#include "fit_tools.hpp"

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

using namespace rockshed;

namespace {

using Row = bench::CsvRow;

double number(const Row& r, const std::string& key, const std::string& path) {
    return bench::csv_number(r, key, path);
}

/// The DEM's read-outs of one scene (SI).
struct Dem {
    double block_force = 0.0; ///< peak F_f [N | N/m]
    double transmitted = 0.0; ///< peak F_t over static [N | N/m]
    double penetration = 0.0; ///< deepest S [m]
    bool second_wave = false;
    double second_wave_time = 0.0; ///< [s]
    double radius_90 = 0.0;        ///< [m]
    bool converged = true;
    bool reached_base = false; ///< 3D: the block reached the base (its F_f, F_t: the strike)
};

/// A flat block whose DEM force peaks at first contact: what its cushion's loading Vσ is
/// measured on (3D, below). SI.
struct FlatMeasure {
    std::string packing;
    double force = 0.0, density = 0.0, velocity = 0.0, area = 0.0, mass = 0.0, diameter = 0.0;
};

/// The default w_S: (0.15/0.1)², so that a scene at S's tolerance, 0.1 T, adds to the objective's
/// S mean what a scene at the forces' ±15 % adds to each force's mean; S has no largest-square
/// term (the forces keep theirs), so it matters without dominating them. ΔS/T rather than
/// ln(S_model/S_DEM): the reaches_slab decision is on S/T, and a shallow block's relative error
/// (a few cm) would weigh as much as a deep block's.
constexpr double kPenetrationWeight = 2.25;

struct Scene {
    std::string id;
    core::ImpactModel model;
    core::ImpactSummary first_wave;
    Dem dem;
    std::string packing; ///< 3D: the cushion (its loading Vσ)
    /// 3D: the study's flat blocks at first contact, to measure Vσ on (null in 2D: the paper's)
    std::shared_ptr<const std::vector<FlatMeasure>> flats;
    double front_rise_ratio = 0.0; ///< the ε_r the model's Vσ was measured with [-]
    /// w_S: the weight of S's error in the objective, w_S (ΔS/T)² (objective) [-]
    double penetration_weight = kPenetrationWeight;
};

Dem dem_of(const Row& r, const std::string& path, bool three_d) {
    Dem d;
    d.block_force = number(r, "dem_peak_impact_N", path);
    d.transmitted = number(r, "dem_peak_transmitted_dynamic_N", path);
    d.penetration = number(r, "dem_max_penetration_m", path);
    d.second_wave = r.count("second_wave_found") && r.at("second_wave_found") == "1";
    if (d.second_wave)
        d.second_wave_time = number(r, "second_wave_time_s", path);
    d.radius_90 =
        number(r, three_d ? "slab_pressure_radius_90_m" : "load_spread_half_width_90_m", path);
    d.converged = !r.count("converged") || r.at("converged") != "0";
    return d;
}

std::vector<Scene> scenes_2d(const std::string& path) {
    std::map<std::string, Row> by_id;
    for (Row& r : bench::read_csv_rows(path))
        by_id[r.at("id")] = std::move(r);
    const studies::SlabStudySettings settings;
    std::vector<Scene> out;
    for (const studies::SlabScene& sc : studies::slab_study_scenes()) {
        const auto it = by_id.find(sc.id);
        if (it == by_id.end())
            throw std::runtime_error(path + ": no row for scene " + sc.id);
        const studies::SceneCase c = studies::slab_scene_case(sc, settings);
        Scene s;
        s.id = sc.id;
        s.model = studies::model_on_dem_scene(c, settings.density);
        s.first_wave = core::simulate_impact(s.model, c.solver).summary;
        s.dem = dem_of(it->second, path, false);
        out.push_back(std::move(s));
    }
    return out;
}

/// The 3D study's cushion density and Vσ for the model. The density is each cushion's
/// (`density_kg_m3`). Vσ by the loading definition (docs/model.md, "The stress-wave
/// velocity"): the Vσ that gives the DEM's force on a flat block at first contact,
/// F = ρ Vσ v0 A', measured on each cushion's flat block (peak within 5 ms of contact;
/// 62–75 m/s on the c = 100 m/s cushions); a cushion without such a block takes the mean
/// of the others. The CSV's main-front speed (`wave_speed_m_s`, 70–110 m/s) is not the
/// loading Vσ: its ratio to it is what k_c fits (docs/model.md, 3D calibration).
std::vector<FlatMeasure> flat_measures(const std::vector<Row>& rows, const std::string& path) {
    std::vector<FlatMeasure> out;
    for (const Row& r : rows) {
        if (r.at("shape") != "flat" || r.at("dem_peak_impact_N").empty() ||
            number(r, "dem_time_to_peak_s", path) > 5e-3)
            continue;
        const double D = number(r, "D_m", path);
        out.push_back({r.at("packing"), number(r, "dem_peak_impact_N", path),
                       number(r, "density_kg_m3", path), number(r, "v0_m_s", path),
                       units::pi * D * D / 4.0, number(r, "M_kg", path), D});
    }
    if (out.empty())
        throw std::runtime_error(path + ": no flat block at first contact to measure Vσ on");
    return out;
}

/// The loading Vσ of one flat block: F = ρ Vσ v0 A R(β), R the flat face's first-contact peak
/// ratio with the front's relaxation over δ = ε_r D (core::front_rise_peak_ratio; R = 1 without
/// it), β = δ ρ Vσ A/(M v0) depends on Vσ: a fixed point (R falls slowly with β) [m/s].
double loading_wave_speed(const FlatMeasure& f, double rise_ratio) {
    const double plain = f.force / (f.density * f.velocity * f.area);
    double vs = plain;
    for (int i = 0; i < 100; ++i) {
        const double beta =
            rise_ratio * f.diameter * f.density * vs * f.area / (f.mass * f.velocity);
        const double next = plain / core::front_rise_peak_ratio(beta);
        if (std::abs(next - vs) < 1e-12 * vs)
            return next;
        vs = next;
    }
    return vs;
}

/// Per cushion (packing) the loading Vσ measured on its flat block; a cushion without one
/// takes the mean of the others.
double packing_wave_speed(const std::vector<FlatMeasure>& flats, const std::string& packing,
                          double rise_ratio) {
    double sum = 0.0;
    for (const FlatMeasure& f : flats) {
        const double vs = loading_wave_speed(f, rise_ratio);
        if (f.packing == packing)
            return vs;
        sum += vs;
    }
    return sum / static_cast<double>(flats.size());
}

/// The scenes with the loading Vσ (and the first wave) for the constants' ε_r: 3D scenes are
/// re-measured when ε_r differs from theirs (`store` holds the copies), 2D scenes as they are.
const std::vector<Scene>& with_loading_speeds(const std::vector<Scene>& scenes,
                                              const core::FiniteCushionConstants& k,
                                              std::vector<Scene>& store) {
    if (scenes.empty() || !scenes.front().flats ||
        scenes.front().front_rise_ratio == k.front_rise_ratio)
        return scenes;
    store = scenes;
    for (Scene& s : store) {
        s.model.wave_speed = packing_wave_speed(*s.flats, s.packing, k.front_rise_ratio);
        s.first_wave = core::simulate_impact(s.model, {}).summary;
        s.front_rise_ratio = k.front_rise_ratio;
    }
    return store;
}

/// 3D rows: the block from shape, D_m, cap_radius_m, cap_height_m (the flat block's edge
/// rounded by edge_radius_m), M_kg, v0_m_s, T_m; the cushion as above.
std::vector<Scene> scenes_3d(const std::string& path) {
    const std::vector<Row> rows = bench::read_csv_rows(path);
    const auto flats = std::make_shared<const std::vector<FlatMeasure>>(flat_measures(rows, path));
    std::vector<Scene> out;
    for (const Row& r : rows) {
        if (r.at("dem_peak_impact_N").empty())
            continue; // a scene not run yet
        core::ShapeParameters p;
        p.diameter = number(r, "D_m", path);
        if (r.at("shape") == "cap") {
            p.kind = core::ShapeKind::Cap;
            p.cap_radius = number(r, "cap_radius_m", path);
            p.cap_height = number(r, "cap_height_m", path);
        } else {
            p.edge_radius = number(r, "edge_radius_m", path);
        }
        Scene s;
        s.id = r.at("id");
        s.model.block = {core::make_profile(p), core::Dimension::Axisymmetric3D};
        s.model.mass = number(r, "M_kg", path);
        s.model.impact_velocity = number(r, "v0_m_s", path);
        s.model.density = number(r, "density_kg_m3", path);
        s.packing = r.at("packing");
        s.flats = flats;
        s.model.wave_speed = packing_wave_speed(*flats, s.packing, 0.0);
        s.model.thickness = number(r, "T_m", path);
        s.first_wave = core::simulate_impact(s.model, {}).summary;
        s.dem = dem_of(r, path, true);
        s.dem.reached_base = r.at("reached_base") == "1";
        out.push_back(std::move(s));
    }
    return out;
}

/// The DEM's read-out of a sampled force: means over 0.5 ms intervals from t = 0, the
/// centred 1 ms moving average (two interval means), its largest value and the samples.
struct Readout {
    double peak = 0.0;
    std::vector<double> time, value;
};

Readout dem_readout(const std::vector<core::FiniteCushionSample>& w,
                    double core::FiniteCushionSample::*field) {
    constexpr double interval = 5e-4;
    Readout r;
    if (w.size() < 2)
        return r;
    std::vector<double> means;
    double acc = 0.0, edge = interval;
    for (std::size_t i = 1; i < w.size(); ++i) {
        double t0 = w[i - 1].time, f0 = w[i - 1].*field;
        const double t1 = w[i].time, f1 = w[i].*field;
        while (t1 >= edge) { // the trapezoid up to the interval's edge
            const double fe = f0 + (f1 - f0) * (edge - t0) / (t1 - t0);
            acc += 0.5 * (f0 + fe) * (edge - t0);
            means.push_back(acc / interval);
            acc = 0.0, t0 = edge, f0 = fe, edge += interval;
        }
        acc += 0.5 * (f0 + f1) * (t1 - t0);
    }
    for (std::size_t j = 0; j < means.size(); ++j) {
        const double avg = j + 1 < means.size() ? 0.5 * (means[j] + means[j + 1]) : means[j];
        r.time.push_back(interval * static_cast<double>(j + 1));
        r.value.push_back(avg);
        r.peak = std::max(r.peak, avg);
    }
    return r;
}

struct Evaluation {
    core::FiniteCushionResult model;
    double block_force = 0.0, transmitted = 0.0; ///< read like the DEM's [N | N/m]
    bool second_wave = false;
    double second_wave_time = 0.0;
    bool in_range = false;
    double e_block = 0.0, e_transmitted = 0.0, e_penetration = 0.0; ///< relative [-]
    double s_over_t = 0.0;                                          ///< (S_model − S_DEM)/T [-]
};

Evaluation evaluate(const Scene& s, const core::FiniteCushionConstants& k) {
    core::FiniteCushionDefinition d;
    d.model = s.model;
    d.constants = k;
    d.settings.keep_waveform = true;
    Evaluation e;
    e.model = core::simulate_finite_cushion(d, s.first_wave);
    const Readout ff = dem_readout(e.model.waveform, &core::FiniteCushionSample::block_force);
    const Readout ft = dem_readout(e.model.waveform, &core::FiniteCushionSample::transmitted_force);
    const bool bound = e.model.regime == core::CushionRegime::ReachesSlab;
    e.block_force = bound ? e.model.peak_block_force : ff.peak;
    e.transmitted = bound ? e.model.peak_transmitted_force : ft.peak;
    const core::SecondWave sw = core::find_second_wave(ff.time, ff.value);
    e.second_wave = sw.found, e.second_wave_time = sw.time;
    // In range: the calibrated ranges (not the 3D flag, which this program sets), the DEM
    // converged and its block not at the base. A model that puts the block on the slab there
    // (reaches_slab, a bound) stays in range with its bound and S = T: a miss, counted (else a
    // fit could lower its objective by driving a scene onto the slab).
    const core::FiniteCushionValidity v = core::finite_cushion_validity(s.model.block.dimension);
    e.in_range = s.dem.converged && !s.dem.reached_base &&
                 e.model.pulse_ratio <= v.max_pulse_ratio &&
                 s.first_wave.impulse / s.first_wave.peak_force >= v.min_pulse_duration &&
                 e.model.size_ratio >= v.min_size_ratio && e.model.size_ratio <= v.max_size_ratio;
    e.e_block = e.block_force / s.dem.block_force - 1.0;
    e.e_transmitted = e.transmitted / s.dem.transmitted - 1.0;
    e.e_penetration = e.model.penetration / s.dem.penetration - 1.0;
    e.s_over_t = (e.model.penetration - s.dem.penetration) / s.model.thickness;
    return e;
}

/// S within the validation's tolerance: ±15 % of the DEM's, or ±0.1 T (a shallow penetration's
/// relative error says little about the block's distance from the slab).
bool penetration_within(const Evaluation& e) {
    return std::abs(e.e_penetration) <= 0.15 || std::abs(e.s_over_t) <= 0.1;
}

/// The objective on the scenes in range: for F_t and F_f each, the mean squared relative
/// error plus the largest squared one; the second wave's mean squared time error; and S's
/// mean w_S (ΔS/T)² (Scene::penetration_weight; 0: the objective without S).
double objective(const std::vector<Scene>& scenes, const core::FiniteCushionConstants& k) {
    double sum_t = 0.0, max_t = 0.0, sum_f = 0.0, max_f = 0.0, sum_w = 0.0, sum_s = 0.0;
    int n = 0, nw = 0;
    std::vector<Scene> store;
    for (const Scene& s : with_loading_speeds(scenes, k, store)) {
        const Evaluation e = evaluate(s, k);
        if (!e.in_range)
            continue;
        ++n;
        sum_t += e.e_transmitted * e.e_transmitted, sum_f += e.e_block * e.e_block;
        max_t = std::max(max_t, e.e_transmitted * e.e_transmitted);
        max_f = std::max(max_f, e.e_block * e.e_block);
        // The second wave: its time where both show one, a miss or a false one as a 30 % error.
        const double ew = s.dem.second_wave && e.second_wave
                              ? e.second_wave_time / s.dem.second_wave_time - 1.0
                              : (s.dem.second_wave != e.second_wave ? 0.3 : 0.0);
        sum_w += ew * ew, ++nw;
        sum_s += s.penetration_weight * e.s_over_t * e.s_over_t;
    }
    return n ? sum_t / n + max_t + sum_f / n + max_f + sum_w / nw + sum_s / n : 0.0;
}

/// When a constant is among the fitted coordinates.
enum class Freed {
    Always,    ///< in every fit
    WhenOn,    ///< when the start has the term on (> 0): a term off stays off, bit for bit
    OnRequest, ///< when asked for (a look: --free NAME, --fit-phi)
};

/// How a constant is searched: its coordinate p and the value it sets.
enum class Axis {
    Log,    ///< p = ln x, x > 0 (capped above)
    LogTan, ///< an angle in (0, π/2): p = ln tan x
    Logit,  ///< a share in (0, 1): p = ln(x/(1 − x)), x = 1/(1 + e^{−p}) (floored at 1e-6)
};

/// One fitted coordinate: a constant, its axis, its cap and the value that turns its term off.
struct FitCoordinate {
    const char* name;                               ///< as --fit prints it (angles: tan name)
    double core::FiniteCushionConstants::*constant; ///< the member it sets
    Axis axis;
    double cap; ///< the largest value taken (Log only)
    double off; ///< the value at which its term is off (WhenOn, OnRequest: freed if not it)
    Freed freed;
};

/// The fit's coordinates, in the order of the simplex's axes (one table: a new term's constant
/// is one row here).
using K = core::FiniteCushionConstants;
constexpr double kNoCap = std::numeric_limits<double>::infinity();
const FitCoordinate kFitCoordinates[] = {
    {"k_c", &K::travel_speed_ratio, Axis::Log, kNoCap, 0.0, Freed::Always},
    {"kappa", &K::dispersion, Axis::Log, 0.49, 0.0, Freed::Always},
    {"lambda", &K::damping_length, Axis::Log, 1e5, 0.0, Freed::Always},
    {"c_s", &K::layer_stiffness_ratio, Axis::Log, kNoCap, 0.0, Freed::Always},
    {"beta_r", &K::return_spread_angle, Axis::LogTan, 0.0, 0.0, Freed::Always},
    {"beta_f", &K::flat_return_spread_angle, Axis::LogTan, 0.0, 0.0, Freed::Always},
    {"eps_r", &K::front_rise_ratio, Axis::Log, 0.5, 0.0, Freed::WhenOn},
    {"n_edge", &K::subsonic_edge_exponent, Axis::Log, 9.0, 0.0, Freed::WhenOn},
    {"eps_w", &K::wall_reflection_excess, Axis::Log, 0.99, 0.0, Freed::WhenOn},
    {"chi", &K::path_shortening, Axis::Logit, 0.0, 1.0, Freed::WhenOn},
    {"psi", &K::return_column_share, Axis::Logit, 0.0, 0.0, Freed::WhenOn},
    {"psi_c", &K::cap_return_column_share, Axis::Logit, 0.0, 0.0, Freed::WhenOn},
    {"eta", &K::footprint_spread, Axis::Log, 99.0, 0.0, Freed::WhenOn},
    {"p_kappa", &K::dispersion_thickness_exponent, Axis::Log, 0.99, 0.0, Freed::WhenOn},
    {"n_a", &K::flight_delay, Axis::Log, 99.0, 0.0, Freed::OnRequest},
    {"n_f", &K::flight_round_trips, Axis::Log, 99.0, 0.0, Freed::OnRequest},
    {"phi", &K::friction_angle, Axis::LogTan, 0.0, 0.0, Freed::OnRequest},
};

/// Nelder–Mead (bench/fit_tools.hpp) from `start` on the coordinates of kFitCoordinates that
/// are freed (always, or when the start has the term on: WhenOn then, OnRequest when named
/// in `requested`) and not named in `held` (kept at the start's value).
core::FiniteCushionConstants fit_all(const std::vector<Scene>& scenes,
                                     const core::FiniteCushionConstants& start,
                                     const std::set<std::string>& requested,
                                     const std::set<std::string>& held) {
    std::vector<const FitCoordinate*> free;
    for (const FitCoordinate& c : kFitCoordinates)
        if (!held.count(c.name) &&
            (c.freed == Freed::Always ||
             (start.*c.constant != c.off && (c.freed == Freed::WhenOn || requested.count(c.name)))))
            free.push_back(&c);
    const auto value = [](const FitCoordinate& c, double p) {
        switch (c.axis) {
        case Axis::LogTan:
            return std::atan(std::exp(p));
        case Axis::Logit:
            return std::max(1e-6, 1.0 / (1.0 + std::exp(-p)));
        default:
            return std::min(c.cap, std::exp(p));
        }
    };
    const auto coordinate = [](const FitCoordinate& c, double x) {
        switch (c.axis) {
        case Axis::LogTan:
            return std::log(std::tan(x));
        case Axis::Logit:
            x = std::clamp(x, 0.01, 0.99);
            return std::log(x / (1.0 - x));
        default:
            return std::log(x);
        }
    };
    const auto make = [&](const bench::Point& p) {
        core::FiniteCushionConstants k = start;
        for (std::size_t i = 0; i < free.size(); ++i)
            k.*free[i]->constant = value(*free[i], p[i]);
        return k;
    };
    bench::Point x0;
    for (const FitCoordinate* c : free)
        x0.push_back(coordinate(*c, start.*c->constant));
    return make(bench::nelder_mead(
        [&](const bench::Point& p) { return objective(scenes, make(p)); }, x0, 0.25, 400, 1e-7));
}

/// A look at a 3D calibration of the layer's modulus c_s alone (Nelder–Mead on log c_s),
/// the other constants the start's (--fit3d-layer-only; the first, soft-cushion study's
/// calibration, docs/model.md).
core::FiniteCushionConstants fit_layer_only(const std::vector<Scene>& scenes,
                                            core::FiniteCushionConstants start) {
    using P = bench::Point;
    const auto make = [&](const P& p) {
        core::FiniteCushionConstants k = start;
        k.layer_stiffness_ratio = std::exp(p[0]);
        return k;
    };
    return make(bench::nelder_mead([&](const P& p) { return objective(scenes, make(p)); },
                                   P{std::log(start.layer_stiffness_ratio)}, 0.5, 200, 1e-9));
}

/// tan β: the median over the scenes of the value that gives the DEM's 90 % radius.
double fit_spread(const std::vector<Scene>& scenes, const core::FiniteCushionConstants& k) {
    std::vector<double> per_scene;
    std::vector<Scene> store;
    for (const Scene& s : with_loading_speeds(scenes, k, store)) {
        const Evaluation e = evaluate(s, k);
        if (e.model.regime == core::CushionRegime::ReachesSlab)
            continue;
        double lo = 0.01, hi = 3.0;
        for (int i = 0; i < 50; ++i) {
            core::FiniteCushionConstants kk = k;
            kk.spread_angle = std::atan(0.5 * (lo + hi));
            (evaluate(s, kk).model.radius_90 < s.dem.radius_90 ? lo : hi) = 0.5 * (lo + hi);
        }
        per_scene.push_back(0.5 * (lo + hi));
    }
    return per_scene.empty() ? std::tan(k.spread_angle) : core::median(per_scene);
}

/// The model's read-out waveforms of one scene, every 1 ms (a look: --dump ID).
std::string dump_scene(const std::vector<Scene>& scenes, const core::FiniteCushionConstants& k,
                       const std::string& id) {
    std::string out;
    for (const Scene& s : scenes) {
        if (s.id != id)
            continue;
        const Evaluation e = evaluate(s, k);
        const Readout ff = dem_readout(e.model.waveform, &core::FiniteCushionSample::block_force);
        const Readout ft =
            dem_readout(e.model.waveform, &core::FiniteCushionSample::transmitted_force);
        // With the block's state and the static parts at that instant (the sample at or just
        // before it): S [m], v [m/s], R_s and R_b [kN] (scripts/heavy_resistance.py reads them).
        std::size_t j = 0;
        const std::vector<core::FiniteCushionSample>& w = e.model.waveform;
        for (std::size_t i = 1; i < ff.time.size() && i < ft.time.size(); i += 2) {
            while (j + 1 < w.size() && w[j + 1].time <= ff.time[i])
                ++j;
            out += fmt::format("{} {:.1f} ms F_f {:.0f} kN F_t {:.0f} kN S {:.4f} m v {:.3f} m/s "
                               "R_s {:.1f} kN R_b {:.1f} kN\n",
                               id, units::to_ms(ff.time[i]), ff.value[i] * 1e-3, ft.value[i] * 1e-3,
                               w[j].penetration, w[j].velocity, w[j].layer_reaction * 1e-3,
                               w[j].bearing_resistance * 1e-3);
        }
    }
    return out;
}

std::string pct(double x) {
    return fmt::format("{:+.1f}", 100.0 * x);
}

std::string report(const std::vector<Scene>& scenes, const core::FiniteCushionConstants& k,
                   const std::string& unit, double to_unit) {
    std::string out = fmt::format(
        "Constants: k_c = {:.3f}, kappa = {:.3f}, lambda = {:.2f} m, tan beta = {:.3f}, c_s = "
        "{:.3f}, zeta = {:.3f}, layer lag = {:.2f} round trips, tan beta_r = {:.3f}, phi = "
        "{:.1f} deg, c_b = {:.3f}, eps_m = {:.3f}, tan beta_f = {:.3f}, eps_r = {:.4f}, eta = "
        "{:.3f}, n_edge = {:.3f}, eps_w = {:.3f}, flight n_a = {:.2f}, n_f = {:.2f} round "
        "trips, chi = {:.3f}, psi = {:.3f}, psi_c = {:.3f}, p_kappa = {:.3f}.\n\n",
        k.travel_speed_ratio, k.dispersion, k.damping_length, std::tan(k.spread_angle),
        k.layer_stiffness_ratio, k.compacted_fraction, k.layer_lag, std::tan(k.return_spread_angle),
        units::rad_to_deg(k.friction_angle), k.bearing_factor, k.bearing_mobilization,
        std::tan(k.flat_return_spread_angle), k.front_rise_ratio, k.footprint_spread,
        k.subsonic_edge_exponent, k.wall_reflection_excess, k.flight_delay, k.flight_round_trips,
        k.path_shortening, k.return_column_share, k.cap_return_column_share,
        k.dispersion_thickness_exponent);
    out +=
        fmt::format("| scene | Π | in range | regime | DEM F_f [{0}] | model F_f [{0}] | err [%] | "
                    "DEM F_t [{0}] | model F_t [{0}] | err [%] | F_t/F_f DEM | F_t/F_f model | "
                    "DEM S [m] | model S [m] | DEM 2nd wave | model 2nd wave | DEM r90 [m] | "
                    "model r90 [m] |\n",
                    unit);
    out += "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    std::vector<double> ef, et, es;
    double wf = 0.0, wt = 0.0, ws = 0.0;
    std::string wf_id, wt_id, ws_id;
    int sw_both = 0, sw_dem = 0, sw_model = 0, nf = 0, nt = 0, ns = 0;
    std::vector<Scene> store;
    for (const Scene& s : with_loading_speeds(scenes, k, store)) {
        const Evaluation e = evaluate(s, k);
        const auto msw = [](bool f, double t) {
            return f ? fmt::format("{:.1f} ms", units::to_ms(t)) : std::string("–");
        };
        out += fmt::format(
            "| {} | {:.2f} | {} | {} | {:.0f} | {:.0f} | {} | {:.0f} | {:.0f} | {} | "
            "{:.2f} | {:.2f} | {:.3f} | {:.3f} | {} | {} | {:.2f} | {:.2f} |\n",
            s.id, e.model.pulse_ratio, e.in_range ? "yes" : "no",
            core::cushion_regime_entry(e.model.regime).keyword, s.dem.block_force * to_unit,
            e.block_force * to_unit, pct(e.e_block), s.dem.transmitted * to_unit,
            e.transmitted * to_unit, pct(e.e_transmitted), s.dem.transmitted / s.dem.block_force,
            e.transmitted / e.block_force, s.dem.penetration, e.model.penetration,
            msw(s.dem.second_wave, s.dem.second_wave_time), msw(e.second_wave, e.second_wave_time),
            s.dem.radius_90, e.model.radius_90);
        if (!e.in_range)
            continue;
        ef.push_back(std::abs(e.e_block)), et.push_back(std::abs(e.e_transmitted));
        if (std::abs(e.e_block) > wf)
            wf = std::abs(e.e_block), wf_id = s.id;
        if (std::abs(e.e_transmitted) > wt)
            wt = std::abs(e.e_transmitted), wt_id = s.id;
        es.push_back(std::abs(e.e_penetration));
        if (std::abs(e.e_penetration) > std::abs(ws))
            ws = e.e_penetration, ws_id = s.id;
        nf += std::abs(e.e_block) <= 0.15, nt += std::abs(e.e_transmitted) <= 0.15;
        ns += penetration_within(e);
        sw_dem += s.dem.second_wave, sw_model += e.second_wave,
            sw_both += s.dem.second_wave && e.second_wave;
    }
    out += fmt::format(
        "\nIn range: {} scenes. F_t: median |e| = {:.1f} %, largest {:.1f} % ({}). F_f: median "
        "|e| = {:.1f} %, largest {:.1f} % ({}). Second wave: DEM {}, model {}, both {}.\n",
        et.size(), et.empty() ? 0.0 : 100.0 * core::median(et), 100.0 * wt, wt_id,
        ef.empty() ? 0.0 : 100.0 * core::median(ef), 100.0 * wf, wf_id, sw_dem, sw_model, sw_both);
    out +=
        fmt::format("Within ±15 %: F_t {} of {}, F_f {} of {}. S (against the DEM's deepest): "
                    "within ±15 % or ±0.1 T {} of {}, median |e| = {:.1f} %, largest {} % ({}).\n",
                    nt, et.size(), nf, ef.size(), ns, es.size(),
                    es.empty() ? 0.0 : 100.0 * core::median(es), pct(ws), ws_id);
    return out;
}

/// The 3D form on the full-scale drop-weight set-ups (coarse evidence,
/// ../shared/reference/slab-load-observations.md): 2, 3 and 5 t weights with a spherical-cap
/// base (assumed R = 0.8 D, h = 0.175 D), on sand (assumed ρ = 1600 kg/m³, Vσ = 100 m/s)
/// 0.3–0.9 m thick on a rigid base; the same set-ups as slab_model_fit --plausibility-3d.
std::string plausibility_3d(const core::FiniteCushionConstants& k) {
    std::string out = "| weight [t] | D [m] | H [m] | T [m] | regime | first wave F_f [kN] | F_f "
                      "[kN] | F_t [kN] | F_t/F_f | S [m] | Π |\n"
                      "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const bench::FullScaleWeight& w : bench::full_scale_weights())
        for (double H : {10.0, 20.0, 30.0})
            for (double T : {0.3, 0.5, 0.7, 0.9}) {
                core::FiniteCushionDefinition d;
                d.model = bench::full_scale_model(w, H, T);
                d.constants = k;
                const core::ImpactSummary fw = core::simulate_impact(d.model, {}).summary;
                const core::FiniteCushionResult r = core::simulate_finite_cushion(d, fw);
                out += fmt::format("| {:.0f} | {:.2f} | {:.0f} | {:.1f} | {} | {:.0f} | {:.0f} | "
                                   "{:.0f} | {:.2f} | {:.3f} | {:.2f} |\n",
                                   units::to_t(w.mass), w.diameter, H, T,
                                   core::cushion_regime_entry(r.regime).keyword,
                                   units::to_kN(fw.peak_force), units::to_kN(r.peak_block_force),
                                   units::to_kN(r.peak_transmitted_force),
                                   r.transmitted_to_block_ratio, r.penetration, r.pulse_ratio);
            }
    return out;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"The finite-cushion model against the 2D and 3D DEM thickness studies"};
    std::string path2d = std::string(ROCKSHED_SOURCE_DIR) + "/docs/slab/scenes.csv";
    std::string path3d, out_md, dump_id;
    bool do_fit = false, plausibility = false, fit3d_layer_only = false, fit_phi = false,
         skip2d = false, hold_edge = false, fit_flight = false, fit_return = false;
    double cs2 = -1.0, kappa = -1.0, eta2 = -1.0, eta3 = -1.0, lag = -1.0, phi2 = -1.0, phi3 = -1.0,
           cb = -1.0, eps = -1.0;
    double rise2 = -1.0, rise3 = -1.0, edge2 = -1.0, edge3 = -1.0, wall2 = -1.0, wall3 = -1.0;
    double chi2 = -1.0, chi3 = -1.0, psi2 = -1.0, psi3 = -1.0, delay3 = -1.0, trips3 = -1.0;
    double s_weight2 = kPenetrationWeight, s_weight3 = kPenetrationWeight;
    double kpow2 = -1.0, kpow3 = -1.0, capfloor2 = -1.0, capfloor3 = -1.0;
    app.add_option("--scenes2d", path2d, "the 2D study's scenes.csv")->check(CLI::ExistingFile);
    app.add_option("--scenes3d", path3d, "the 3D study's scenes.csv")->check(CLI::ExistingFile);
    app.add_option("--dump", dump_id,
                   "print the model's read-out waveforms of this scene (a look)");
    app.add_option("--out", out_md, "write the tables (Markdown) to this file");
    app.add_flag("--fit", do_fit, "calibrate each dimension's constants");
    app.add_flag("--fit3d-layer-only", fit3d_layer_only,
                 "3D: fit only c_s, the other constants as they are (a look)");
    app.add_flag("--plausibility-3d", plausibility,
                 "the 3D constants on the full-scale drop-weight tests' set-ups");
    app.add_option("--cs", cs2, "override c_s (2D and 3D) for a look");
    app.add_option("--kappa", kappa, "override the dispersion κ (2D and 3D) for a look");
    app.add_option("--eta2d", eta2,
                   "override the 2D footprint spread η (0: off; > 0: fitted with --fit)");
    app.add_option("--eta3d", eta3,
                   "override the 3D footprint spread η (0: off; > 0: fitted with --fit)");
    app.add_option("--lag", lag, "override the layer's lag in round trips");
    app.add_option("--phi2d", phi2, "override the 2D bearing's friction angle [deg] for a look");
    app.add_option("--phi3d", phi3, "override the 3D bearing's friction angle [deg] for a look");
    app.add_option("--cb", cb, "override the bearing factor c_b (2D and 3D; 0: off) for a look");
    app.add_option("--eps", eps, "override the bearing's mobilization S/B (2D and 3D) for a look");
    // One override per dimension: --NAME2d and --NAME3d
    const auto per_dimension = [&app](const std::string& name, const std::string& what,
                                      double& two_d, double& three_d) {
        app.add_option("--" + name + "2d", two_d, "override the 2D " + what);
        app.add_option("--" + name + "3d", three_d, "override the 3D " + what);
    };
    per_dimension("rise", "front's depth ratio ε_r (0: off) for a look", rise2, rise3);
    per_dimension("edge", "subsonic edge's exponent n (0: off; > 0: fitted with --fit)", edge2,
                  edge3);
    per_dimension("wall", "slab's reflection excess ε_w (0: off; > 0: fitted with --fit)", wall2,
                  wall3);
    per_dimension("chi", "path's shortening χ (1: off; < 1: fitted with --fit)", chi2, chi3);
    per_dimension("psi", "return's unspread share ψ (0: off; > 0: fitted with --fit)", psi2, psi3);
    per_dimension(
        "kappa-power",
        "travel spread's thickness exponent p, κ (L/T)^p (0: off; > 0: fitted with --fit)", kpow2,
        kpow3);
    per_dimension("psi-cap", "return's unspread share ψ_c onto a cap (0: off; > 0: fitted)",
                  capfloor2, capfloor3);
    app.add_flag("--hold-edge", hold_edge,
                 "with --fit: keep the subsonic edge's n as given (measured on the waveforms)");
    app.add_option("--flight-delay3d", delay3,
                   "override the 3D cushion flight's delay n_a in round trips (0: off; --fit fits "
                   "it when on)");
    app.add_option("--flight-trips3d", trips3,
                   "override the 3D cushion flight's length n_f in round trips (0: off)");
    per_dimension("s-weight", "weight w_S of S's error (ΔS/T)² in the objective (0: none)",
                  s_weight2, s_weight3);
    app.add_flag("--skip-2d", skip2d, "only the 3D study (a look; not with --out)");
    app.add_flag("--fit-flight", fit_flight,
                 "with --fit: fit the cushion flight's n_a and n_f too, when on (a look)");
    app.add_flag("--fit-return-only", fit_return,
                 "with --fit: fit only χ and ψ (the returning wave), the others as they are");
    app.add_flag("--fit-phi", fit_phi, "with --fit: fit the friction angle φ too (a look)");
    std::vector<std::string> names, free_names, hold_names, only_names;
    for (const FitCoordinate& c : kFitCoordinates)
        names.emplace_back(c.name);
    app.add_option("--free", free_names,
                   "with --fit: fit these constants too (names as --fit prints them)")
        ->check(CLI::IsMember(names));
    app.add_option("--hold", hold_names, "with --fit: keep these constants as they are")
        ->check(CLI::IsMember(names));
    app.add_option("--only", only_names, "with --fit: fit only these constants (a look)")
        ->check(CLI::IsMember(names));
    CLI11_PARSE(app, argc, argv);
    std::set<std::string> requested(free_names.begin(), free_names.end()),
        held(hold_names.begin(), hold_names.end());
    if (fit_phi)
        requested.insert("phi");
    if (hold_edge)
        held.insert("n_edge");
    if (fit_flight)
        requested.insert({"n_a", "n_f"});
    if (fit_return)
        only_names.insert(only_names.end(), {"chi", "psi"});
    if (!only_names.empty()) {
        requested.insert(only_names.begin(), only_names.end());
        for (const std::string& n : names)
            if (!requested.count(n))
                held.insert(n);
    }
    // The overrides (a value < 0: not given), each onto its constant in 2D and in 3D
    const double none = -1.0;
    const std::tuple<double K::*, const double*, const double*> overrides[] = {
        {&K::layer_stiffness_ratio, &cs2, &cs2},
        {&K::dispersion, &kappa, &kappa},
        {&K::layer_lag, &lag, &lag},
        {&K::bearing_factor, &cb, &cb},
        {&K::bearing_mobilization, &eps, &eps},
        {&K::footprint_spread, &eta2, &eta3},
        {&K::front_rise_ratio, &rise2, &rise3},
        {&K::subsonic_edge_exponent, &edge2, &edge3},
        {&K::wall_reflection_excess, &wall2, &wall3},
        {&K::path_shortening, &chi2, &chi3},
        {&K::return_column_share, &psi2, &psi3},
        {&K::dispersion_thickness_exponent, &kpow2, &kpow3},
        {&K::cap_return_column_share, &capfloor2, &capfloor3},
        {&K::flight_delay, &none, &delay3},
        {&K::flight_round_trips, &none, &trips3},
    };
    if (skip2d && !out_md.empty()) {
        fmt::print(stderr, "finite_cushion_fit: error: --skip-2d writes no --out file\n");
        return 1;
    }
    try {
        std::string md;
        const auto one = [&](std::vector<Scene> scenes, core::Dimension dim,
                             const std::string& title, const std::string& unit, double to_unit) {
            for (Scene& s : scenes)
                s.penetration_weight = dim == core::Dimension::Plane2D ? s_weight2 : s_weight3;
            core::FiniteCushionConstants k = core::calibrated_finite_cushion_constants(dim);
            const bool plane = dim == core::Dimension::Plane2D;
            for (const auto& [constant, two_d, three_d] : overrides)
                if (const double v = plane ? *two_d : *three_d; v >= 0.0)
                    k.*constant = v;
            if (const double phi = plane ? phi2 : phi3; phi >= 0.0)
                k.friction_angle = units::deg_to_rad(phi);
            if (do_fit) {
                const bool layer_only = dim == core::Dimension::Axisymmetric3D && fit3d_layer_only;
                k = layer_only ? fit_layer_only(scenes, k) : fit_all(scenes, k, requested, held);
                if (only_names.empty()) // β from the radii, unless only named constants move
                    k.spread_angle = std::atan(fit_spread(scenes, k));
                std::string values = fmt::format("tan beta {:.9g}", std::tan(k.spread_angle));
                for (const FitCoordinate& c : kFitCoordinates)
                    values += c.axis == Axis::LogTan
                                  ? fmt::format(" tan {} {:.9g}", c.name, std::tan(k.*c.constant))
                                  : fmt::format(" {} {:.9g}", c.name, k.*c.constant);
                fmt::print("{}: fit objective {:.5f}; {}\n", title, objective(scenes, k), values);
            } else
                fmt::print("{}: objective {:.5f}\n", title, objective(scenes, k));
            if (!dump_id.empty())
                fmt::print("{}", dump_scene(scenes, k, dump_id));
            md += "## " + title + "\n\n" + report(scenes, k, unit, to_unit) + "\n";
        };
        if (!skip2d)
            one(scenes_2d(path2d), core::Dimension::Plane2D, "2D (docs/slab/scenes.csv)", "kN/m",
                1e-3);
        if (!path3d.empty())
            one(scenes_3d(path3d), core::Dimension::Axisymmetric3D, "3D (" + path3d + ")", "kN",
                1e-3);
        if (plausibility)
            md += "## 3D on the full-scale drop weights\n\n" +
                  plausibility_3d(
                      core::calibrated_finite_cushion_constants(core::Dimension::Axisymmetric3D));
        fmt::print("{}", md);
        if (!out_md.empty()) {
            files::OutputSet outputs;
            outputs.add(out_md, "<!-- generated by bench/finite_cushion_fit.cpp -->\n" + md);
            outputs.commit();
        }
    } catch (const std::exception& e) {
        fmt::print(stderr, "finite_cushion_fit: error: {}\n", e.what());
        return 1;
    }
    return 0;
}
