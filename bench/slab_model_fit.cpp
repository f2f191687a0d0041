// The transmitted-force model against the DEM thickness study: calibrates the model's
// constants (core::TransmissionConstants) on docs/slab/scenes.csv and writes the
// validation table of docs/slab-load.md and docs/validation.md.
//
//   slab_model_fit [--scenes docs/slab/scenes.csv] [--fit] [--out FILE.md] [--csv FILE.csv]
//                  [--kc X --kappa X --lambda X --tan-beta X]
//
// Without --fit the model runs with the program's constants (or those given) on every
// scene; --fit searches k_c, κ, λ (Nelder–Mead) and tan β (bisection on the load-spread
// half-widths) and prints the constants found. The model needs no DEM run: the DEM's
// figures are read from the study's CSV (bench/slab_study writes it).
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
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

using namespace rockshed;

namespace {

/// The DEM's figures of one scene (docs/slab/scenes.csv, SI).
struct DemFigures {
    double peak_transmitted = 0.0; ///< over static [N/m]
    double time_transmitted = 0.0; ///< [s]
    bool second_wave = false;
    double second_wave_time = 0.0; ///< [s]
    double second_wave_peak = 0.0; ///< [N/m]
    double half_width_50 = 0.0;    ///< [m]
    double half_width_90 = 0.0;    ///< [m]
    bool converged = false;
};

std::map<std::string, DemFigures> read_scenes_csv(const std::string& path) {
    std::map<std::string, DemFigures> out;
    for (const bench::CsvRow& c : bench::read_csv_rows(path)) {
        const auto num = [&](const char* key) { return bench::csv_number(c, key, path); };
        DemFigures d;
        d.peak_transmitted = num("dem_peak_transmitted_dynamic_N");
        d.time_transmitted = num("dem_time_to_peak_transmitted_s");
        d.second_wave = c.at("second_wave_found") == "1";
        if (d.second_wave)
            d.second_wave_time = num("second_wave_time_s"),
            d.second_wave_peak = num("second_wave_peak_N");
        d.half_width_50 = num("load_spread_half_width_50_m");
        d.half_width_90 = num("load_spread_half_width_90_m");
        d.converged = c.at("converged") == "1";
        out[c.at("id")] = d;
    }
    return out;
}

/// One scene: its model (first wave included) and the DEM's figures.
struct FitScene {
    studies::SlabScene scene;
    core::ImpactModel model;
    core::ImpactSummary first_wave;
    DemFigures dem;
    double penetration_ratio = 0.0; ///< the model's S_end / T
};

struct SceneError {
    core::TransmissionResult model;
    bool in_range = false;
    double peak_error = 0.0; ///< (model − DEM) / DEM [-]
    double time_error = 0.0; ///< of the peak of F_t [-]
    bool second_wave_compared = false;
    double second_wave_time_error = 0.0;
    double second_wave_peak_error = 0.0;
    double half_width_90_error = 0.0;
};

bool in_validity_range(const FitScene& s, const core::TransmissionResult& m) {
    const core::TransmissionValidity v = core::transmission_validity();
    return s.dem.converged && s.penetration_ratio <= v.max_penetration_ratio &&
           m.pulse_ratio >= v.min_pulse_ratio && m.pulse_ratio <= v.max_pulse_ratio &&
           m.size_ratio >= v.min_size_ratio && m.size_ratio <= v.max_size_ratio &&
           s.first_wave.impulse / s.first_wave.peak_force >= v.min_pulse_duration &&
           s.model.impact_velocity >= v.min_impact_velocity;
}

SceneError evaluate(const FitScene& s, const core::TransmissionConstants& k) {
    core::TransmissionSettings settings;
    settings.keep_waveform = false;
    SceneError e;
    e.model = core::simulate_transmission(s.model, s.first_wave, k, settings);
    e.in_range = in_validity_range(s, e.model);
    e.peak_error = e.model.peak_transmitted_force / s.dem.peak_transmitted - 1.0;
    e.time_error = e.model.time_to_peak_transmitted / s.dem.time_transmitted - 1.0;
    e.second_wave_compared = s.dem.second_wave && e.model.second_wave_found;
    if (e.second_wave_compared) {
        e.second_wave_time_error = e.model.second_wave_time / s.dem.second_wave_time - 1.0;
        e.second_wave_peak_error = e.model.second_wave_peak_force / s.dem.second_wave_peak - 1.0;
    }
    e.half_width_90_error = e.model.spread.half_width_90 / s.dem.half_width_90 - 1.0;
    return e;
}

/// The calibration's objective on the scenes inside the validity range: mean squared
/// peak error, the largest squared peak error, and a quarter of the mean squared error
/// of the second wave's time.
double objective(const std::vector<FitScene>& scenes, const core::TransmissionConstants& k) {
    double sum = 0.0, worst = 0.0, sw = 0.0;
    int n = 0, nsw = 0;
    for (const FitScene& s : scenes) {
        const SceneError e = evaluate(s, k);
        if (!e.in_range)
            continue;
        sum += e.peak_error * e.peak_error, ++n;
        worst = std::max(worst, e.peak_error * e.peak_error);
        if (e.second_wave_compared)
            sw += e.second_wave_time_error * e.second_wave_time_error, ++nsw;
    }
    return (n ? sum / n : 0.0) + worst + 0.25 * (nsw ? sw / nsw : 0.0);
}

/// Nelder–Mead on (k_c, κ, λ) in log coordinates (bench/fit_tools.hpp).
core::TransmissionConstants fit(const std::vector<FitScene>& scenes,
                                core::TransmissionConstants start) {
    using P = bench::Point;
    const auto make = [&](const P& p) {
        core::TransmissionConstants k = start;
        k.travel_speed_ratio = std::exp(p[0]);
        k.dispersion = std::min(0.49, std::exp(p[1]));
        k.damping_length = std::exp(p[2]);
        return k;
    };
    const P x0 = {std::log(start.travel_speed_ratio), std::log(start.dispersion),
                  std::log(start.damping_length)};
    return make(bench::nelder_mead([&](const P& p) { return objective(scenes, make(p)); }, x0, 0.2,
                                   300, 1e-9));
}

/// tan β from the DEM's 90 % half-widths (median of the scenes' tan β that match each).
double fit_spread(const std::vector<FitScene>& scenes) {
    std::vector<double> per_scene;
    for (const FitScene& s : scenes) {
        double lo = 0.01, hi = 3.0;
        for (int i = 0; i < 60; ++i) {
            const double mid = 0.5 * (lo + hi);
            const core::LoadSpread sp =
                core::load_spread(0.5 * s.first_wave.projected_area_at_peak,
                                  s.model.thickness * mid, 1.0, s.model.block.dimension);
            (sp.half_width_90 < s.dem.half_width_90 ? lo : hi) = mid;
        }
        per_scene.push_back(0.5 * (lo + hi));
    }
    return core::median(per_scene);
}

std::string pct(double x) {
    return fmt::format("{:+.1f}", 100.0 * x);
}

std::string report(const std::vector<FitScene>& scenes, const core::TransmissionConstants& k) {
    std::string out;
    out += fmt::format("Constants: k_c = {:.3f}, kappa = {:.3f}, lambda = {:.2f} m, "
                       "tan beta = {:.3f} (beta = {:.1f} deg).\n\n",
                       k.travel_speed_ratio, k.dispersion, k.damping_length,
                       std::tan(k.spread_angle), k.spread_angle * 180.0 / 3.14159265358979);
    out += "| scene | Pi | D/T | in range | DEM F_t [kN/m] | model F_t [kN/m] | error [%] | "
           "DEM t(F_t) [ms] | model t(F_t) [ms] | DEM 2nd wave [ms] | model 2nd wave [ms] | "
           "time error [%] | DEM 2nd peak [kN/m] | model 2nd peak [kN/m] | DEM a90 [m] | "
           "model a90 [m] |\n";
    out += "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    std::vector<double> in_peak, in_abs, sw_time;
    double worst = 0.0;
    std::string worst_id;
    for (const FitScene& s : scenes) {
        const SceneError e = evaluate(s, k);
        const auto kn = [](double x) { return fmt::format("{:.0f}", units::to_kN(x)); };
        const auto msv = [](double x) { return fmt::format("{:.1f}", units::to_ms(x)); };
        out += fmt::format(
            "| {} | {:.2f} | {:.2f} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | "
            "{:.2f} | {:.2f} |\n",
            s.scene.id, e.model.pulse_ratio, e.model.size_ratio, e.in_range ? "yes" : "no",
            kn(s.dem.peak_transmitted), kn(e.model.peak_transmitted_force), pct(e.peak_error),
            msv(s.dem.time_transmitted), msv(e.model.time_to_peak_transmitted),
            s.dem.second_wave ? msv(s.dem.second_wave_time) : "–",
            e.model.second_wave_found ? msv(e.model.second_wave_time) : "–",
            e.second_wave_compared ? pct(e.second_wave_time_error) : "–",
            s.dem.second_wave ? kn(s.dem.second_wave_peak) : "–",
            e.model.second_wave_found ? kn(e.model.second_wave_peak_force) : "–",
            s.dem.half_width_90, e.model.spread.half_width_90);
        if (e.in_range) {
            in_peak.push_back(e.peak_error);
            in_abs.push_back(std::abs(e.peak_error));
            if (std::abs(e.peak_error) > worst)
                worst = std::abs(e.peak_error), worst_id = s.scene.id;
            if (e.second_wave_compared)
                sw_time.push_back(std::abs(e.second_wave_time_error));
        }
    }
    out += fmt::format(
        "\nInside the validity range: {} scenes; peak F_t error median |e| = {:.1f} %, largest "
        "{:.1f} % ({}); second-wave time: {} scenes compared, median |e| = {:.1f} %, largest "
        "{:.1f} %.\n",
        in_abs.size(), in_abs.empty() ? 0.0 : 100.0 * core::median(in_abs), 100.0 * worst, worst_id,
        sw_time.size(), sw_time.empty() ? 0.0 : 100.0 * core::median(sw_time),
        sw_time.empty() ? 0.0 : 100.0 * *std::max_element(sw_time.begin(), sw_time.end()));
    return out;
}

/// The 3D axisymmetric form on full-scale drop-weight tests (coarse evidence,
/// ../shared/reference/slab-load-observations.md): weights of 2, 3 and 5 t with a
/// spherical-cap base (assumed: R = 0.8 D, h = 0.175 D, as the paper's type 2 scaled),
/// on sand (assumed ρ = 1600 kg/m³, Vσ = 100 m/s) over a rigid base.
std::string plausibility_3d() {
    std::string out = "| weight [t] | D [m] | H [m] | T [m] | F_f [kN] | F_t [kN] | F_t/F_f | "
                      "Π | a90 [m] | valid |\n|---|---|---|---|---|---|---|---|---|---|\n";
    const core::TransmissionConstants k = core::calibrated_transmission_constants();
    for (const bench::FullScaleWeight& w : bench::full_scale_weights())
        for (double H : {10.0, 20.0, 30.0})
            for (double T : {0.5, 0.7, 0.9}) {
                const core::ImpactModel m = bench::full_scale_model(w, H, T);
                const core::ImpactSummary fw = core::simulate_impact(m, {}).summary;
                core::TransmissionSettings settings;
                settings.keep_waveform = false;
                const core::TransmissionResult r = core::simulate_transmission(m, fw, k, settings);
                out +=
                    fmt::format("| {:.0f} | {:.2f} | {:.0f} | {:.1f} | {:.0f} | {:.0f} | {:.2f} | "
                                "{:.2f} | {:.2f} | {} |\n",
                                units::to_t(w.mass), w.diameter, H, T, units::to_kN(fw.peak_force),
                                units::to_kN(r.peak_transmitted_force),
                                r.transmitted_to_impact_ratio, r.pulse_ratio,
                                r.spread.half_width_90, r.valid ? "yes" : "no (reaches the slab)");
            }
    return out;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"The transmitted-force model against the DEM thickness study"};
    std::string scenes_path = std::string(ROCKSHED_SOURCE_DIR) + "/docs/slab/scenes.csv";
    std::string out_md;
    bool do_fit = false, plausibility = false;
    core::TransmissionConstants k = core::calibrated_transmission_constants();
    double tan_beta = std::tan(k.spread_angle);
    app.add_option("--scenes", scenes_path, "the study's scenes.csv")->check(CLI::ExistingFile);
    app.add_option("--out", out_md, "write the validation table (Markdown) to this file");
    app.add_flag("--fit", do_fit, "calibrate the constants on the scenes");
    app.add_flag("--plausibility-3d", plausibility,
                 "also the 3D form on the full-scale drop-weight tests' set-ups");
    app.add_option("--kc", k.travel_speed_ratio, "k_c")->check(CLI::PositiveNumber);
    app.add_option("--kappa", k.dispersion, "kappa")->check(CLI::Range(1e-6, 0.49));
    app.add_option("--lambda", k.damping_length, "lambda [m]")->check(CLI::PositiveNumber);
    app.add_option("--tan-beta", tan_beta, "tan beta")->check(CLI::PositiveNumber);
    CLI11_PARSE(app, argc, argv);
    k.spread_angle = std::atan(tan_beta);
    try {
        const std::map<std::string, DemFigures> dem = read_scenes_csv(scenes_path);
        const studies::SlabStudySettings settings;
        std::vector<FitScene> scenes;
        for (const studies::SlabScene& sc : studies::slab_study_scenes()) {
            const auto it = dem.find(sc.id);
            if (it == dem.end())
                throw std::runtime_error(scenes_path + ": no row for scene " + sc.id);
            const studies::SceneCase c = studies::slab_scene_case(sc, settings);
            FitScene s;
            s.scene = sc;
            s.model = studies::model_on_dem_scene(c, settings.density);
            s.first_wave = core::simulate_impact(s.model, c.solver).summary;
            s.dem = it->second;
            s.penetration_ratio = s.first_wave.penetration_at_end / s.model.thickness;
            scenes.push_back(std::move(s));
        }
        if (do_fit) {
            k.spread_angle = std::atan(fit_spread(scenes));
            k = fit(scenes, k);
            fmt::print("fit: objective {:.5f}\n", objective(scenes, k));
        }
        std::string table = report(scenes, k);
        if (plausibility)
            table += "\n## 3D plausibility (full-scale drop weights)\n\n" + plausibility_3d();
        fmt::print("{}", table);
        if (!out_md.empty()) {
            files::OutputSet outputs;
            outputs.add(out_md, "<!-- generated by bench/slab_model_fit.cpp -->\n" + table);
            outputs.commit();
        }
    } catch (const std::exception& e) {
        fmt::print(stderr, "slab_model_fit: error: {}\n", e.what());
        return 1;
    }
    return 0;
}
