// Speed against error of the analytical model's integrators, on the bundled examples.
// For each case: µs per full waveform (median of repeated runs), steps, and the error
// of the peak force, time to peak, first-wave duration and impulse against the
// adaptive integrator at rtol = 1e-13.
//
//   bench_model [--repeat N] [--out FILE.md] [--finite-cushion-only] [--doublings K]
//               EXAMPLE.toml...
#include "rockshed/core/finite_cushion.hpp"
#include "rockshed/core/impact_model.hpp"
#include "rockshed/core/statistics.hpp"
#include "rockshed/core/transmitted_force.hpp"
#include "rockshed/core/uncertainty.hpp"
#include "rockshed/files/output_file.hpp"
#include "rockshed/input/case.hpp"
#include "rockshed/input/case_file.hpp"

#include "rockshed/input/speed_error_scenes.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using namespace rockshed;

namespace {

struct Method {
    std::string name;
    core::SolverSettings settings;
};

std::vector<Method> methods() {
    std::vector<Method> out;
    for (double rtol : {1e-6, 1e-8, 1e-10}) {
        core::SolverSettings s;
        s.rtol = rtol;
        out.push_back({fmt::format("adaptive rtol {:g}", rtol), s});
    }
    for (double dt : {2e-4, 5e-5, 1e-5}) {
        core::SolverSettings s;
        s.integrator = core::Integrator::Paper;
        s.dt = dt;
        s.duration = 0.1; // the paper's 100 ms
        out.push_back({fmt::format("paper dt {:g} ms", dt * 1e3), s});
    }
    return out;
}

std::string machine() {
    return fmt::format("{}, flags \"{}\"", rockshed::input::machine_description(),
                       ROCKSHED_BENCH_FLAGS);
}

double rel(double a, double b) {
    return b == 0.0 ? std::abs(a) : std::abs(a - b) / std::abs(b);
}

/// The largest relative error of F_f, F_t and S of `f` against `ref`.
double worst_error(const core::FiniteCushionResult& f, const core::FiniteCushionResult& ref) {
    return std::max({rel(f.peak_block_force, ref.peak_block_force),
                     rel(f.peak_transmitted_force, ref.peak_transmitted_force),
                     rel(f.penetration, ref.penetration)});
}

/// The finite cushion (core/finite_cushion): µs of a whole case (first wave, summary only,
/// then the finite-cushion run without its waveform, F_t included), and the error of its
/// peaks and penetration at the program's step (N = 20, the step doubled after the pulse)
/// against N = 640 at a fixed step; the same for the Monte Carlo's run (peaks only, its N).
std::string finite_cushion_section(const std::vector<std::string>& cases, int repeat,
                                   int doublings) {
    core::FiniteCushionSettings program, fine, monte_carlo;
    program.tail_step_doublings = monte_carlo.tail_step_doublings = doublings;
    fine.steps_per_travel = 640.0;
    fine.tail_step_doublings = 0;
    monte_carlo.peak_only = true;
    monte_carlo.steps_per_travel = core::MonteCarloSettings{}.finite_cushion_steps_per_travel;
    monte_carlo.edge_share_per_step = core::MonteCarloSettings{}.edge_share_per_step;
    std::string md = "\n## The finite cushion: a whole case\n\n";
    md += fmt::format(
        "Median of {} runs of `simulate_impact` (adaptive rtol 1e-10, summary only) followed by "
        "`finite_cushion` (no waveform, the calibrated constants, steps_per_travel = {}, the step "
        "doubled up to {} times after the pulse); errors of F_f, F_t and S against "
        "steps_per_travel = {} at a fixed step; the last two columns the Monte Carlo's run "
        "(peaks only, steps_per_travel = {}): its steps and its largest error of the three.\n\n",
        repeat, program.steps_per_travel, program.tail_step_doublings, fine.steps_per_travel,
        monte_carlo.steps_per_travel);
    md += "| case | regime | first wave µs | finite cushion µs | total µs | steps | F_f err | F_t "
          "err | S err | MC steps | MC worst err |\n"
          "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& path : cases) {
        const input::Case c = *input::read_case_file(path, {.model = true}).model;
        if (!(c.impact_model.thickness > 0.0))
            continue;
        const std::string name = std::filesystem::path(path).stem().string();
        core::SolverSettings summary_only;
        summary_only.keep_waveform = false;
        std::vector<double> us_first, us_finite, total;
        core::ImpactSummary s;
        core::FiniteCushionResult f;
        try {
            for (int r = 0; r < repeat; ++r) {
                const auto t0 = std::chrono::steady_clock::now();
                s = core::simulate_impact(c.impact_model, summary_only).summary;
                const auto t1 = std::chrono::steady_clock::now();
                f = core::finite_cushion(c.impact_model, s, program);
                const auto t2 = std::chrono::steady_clock::now();
                us_first.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
                us_finite.push_back(std::chrono::duration<double, std::micro>(t2 - t1).count());
                total.push_back(us_first.back() + us_finite.back());
            }
            const core::FiniteCushionResult ref = core::finite_cushion(c.impact_model, s, fine);
            const core::FiniteCushionResult mc =
                core::finite_cushion(c.impact_model, s, monte_carlo);
            md += fmt::format(
                "| {} | {} | {:.1f} | {:.1f} | {:.1f} | {} | {:.1e} | {:.1e} | {:.1e} | {} | "
                "{:.1e} |\n",
                name, core::cushion_regime_entry(f.regime).keyword, core::median(us_first),
                core::median(us_finite), core::median(total), f.steps,
                rel(f.peak_block_force, ref.peak_block_force),
                rel(f.peak_transmitted_force, ref.peak_transmitted_force),
                rel(f.penetration, ref.penetration), mc.steps, worst_error(mc, ref));
        } catch (const std::exception& e) {
            md += fmt::format("| {} | refused: {} | | | | | | | | | |\n", name, e.what());
        }
    }
    return md;
}

} // namespace

int main(int argc, char** argv) {
    int repeat = 201;
    bool finite_only = false;
    int doublings = core::FiniteCushionSettings{}.tail_step_doublings;
    std::string out_file;
    std::vector<std::string> cases;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--repeat" && i + 1 < argc)
            repeat = std::stoi(argv[++i]);
        else if (a == "--out" && i + 1 < argc)
            out_file = argv[++i];
        else if (a == "--finite-cushion-only")
            finite_only = true;
        else if (a == "--doublings" && i + 1 < argc)
            doublings = std::stoi(argv[++i]); // the finite cushion's tail_step_doublings
        else
            cases.push_back(a);
    }
    if (cases.empty()) {
        fmt::print(stderr, "usage: bench_model [--repeat N] [--out FILE.md] "
                           "[--finite-cushion-only] [--doublings K] EXAMPLE.toml...\n");
        return 2;
    }
    if (finite_only) { // the whole-case table alone
        const std::string md =
            fmt::format("# The finite cushion: a whole case\n\nMachine: {}.\n", machine()) +
            finite_cushion_section(cases, repeat, doublings);
        fmt::print("{}", md);
        if (!out_file.empty())
            files::write_file_atomically(out_file, md);
        return 0;
    }
    std::string md = "# Analytical model: speed against error\n\n";
    md +=
        fmt::format("Machine: {}. One core, median of {} runs of `simulate_impact` per cell "
                    "(whole waveform, summary included). Errors are relative, against the adaptive "
                    "integrator at rtol = 1e-13.\n\n",
                    machine(), repeat);
    md += "| case | method | µs/waveform | steps | peak force err | time-to-peak err | duration "
          "err | impulse err |\n";
    md += "|---|---|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& path : cases) {
        const input::Case c = *input::read_case_file(path, {.model = true}).model;
        core::SolverSettings ref_settings;
        ref_settings.rtol = 1e-13;
        const auto ref = core::simulate_impact(c.impact_model, ref_settings).summary;
        const std::string name = std::filesystem::path(path).stem().string();
        for (const auto& m : methods()) {
            core::ImpactSummary s;
            std::vector<double> us;
            try {
                for (int r = 0; r < repeat; ++r) {
                    const auto t0 = std::chrono::steady_clock::now();
                    auto result = core::simulate_impact(c.impact_model, m.settings);
                    const auto t1 = std::chrono::steady_clock::now();
                    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
                    s = std::move(result.summary);
                }
            } catch (const std::exception& e) {
                md += fmt::format("| {} | {} | refused: {} | | | | | |\n", name, m.name, e.what());
                continue;
            }
            md += fmt::format(
                "| {} | {} | {:.1f} | {} | {:.1e} | {:.1e} | {:.1e} | {:.1e} |\n", name, m.name,
                core::median(us), s.steps, rel(s.peak_force, ref.peak_force),
                rel(s.time_to_peak, ref.time_to_peak),
                rel(s.first_wave_duration, ref.first_wave_duration), rel(s.impulse, ref.impulse));
        }
    }
    // The load on the slab (core/transmitted_force): µs per case after the first wave,
    // and its peak error at the program's step (τ/60) against a step ten times finer.
    md += "\n## The load on the slab: transmitted force and second wave\n\n";
    md += fmt::format("Median of {} runs of `simulate_transmission` (no waveform kept) after the "
                      "first wave (adaptive rtol 1e-10, summary only, as batch and the Monte Carlo "
                      "run it), with the calibrated constants; the error "
                      "of the peak F_t and of its time at steps_per_travel = {} (the program's) "
                      "and {} (the Monte Carlo's) against 1200; steps as taken (the run without "
                      "a waveform stops once its results are settled).\n\n",
                      repeat, core::TransmissionSettings{}.steps_per_travel,
                      core::MonteCarloSettings{}.transmission_steps_per_travel);
    md += "| case | first wave µs | F_t µs | total µs | steps | F_t peak err | t(F_t) err | F_t "
          "peak err (Monte Carlo's N) |\n";
    md += "|---|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& path : cases) {
        const input::Case c = *input::read_case_file(path, {.model = true}).model;
        if (!(c.impact_model.thickness > 0.0))
            continue;
        const std::string name = std::filesystem::path(path).stem().string();
        const core::TransmissionConstants k = core::calibrated_transmission_constants();
        core::TransmissionSettings fine, coarse, program;
        fine.keep_waveform = coarse.keep_waveform = program.keep_waveform = false;
        fine.steps_per_travel = 1200.0;
        coarse.steps_per_travel = core::MonteCarloSettings{}.transmission_steps_per_travel;
        std::vector<double> us_first, us_slab;
        core::SolverSettings summary_only; // adaptive rtol 1e-10, no samples kept
        summary_only.keep_waveform = false;
        core::ImpactSummary s;
        core::TransmissionResult t;
        try {
            for (int r = 0; r < repeat; ++r) {
                const auto t0 = std::chrono::steady_clock::now();
                s = core::simulate_impact(c.impact_model, summary_only).summary;
                const auto t1 = std::chrono::steady_clock::now();
                t = core::simulate_transmission(c.impact_model, s, k, program);
                const auto t2 = std::chrono::steady_clock::now();
                us_first.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
                us_slab.push_back(std::chrono::duration<double, std::micro>(t2 - t1).count());
            }
            const auto ref = core::simulate_transmission(c.impact_model, s, k, fine);
            const auto rough = core::simulate_transmission(c.impact_model, s, k, coarse);
            std::vector<double> total(us_first.size());
            for (std::size_t i = 0; i < total.size(); ++i)
                total[i] = us_first[i] + us_slab[i];
            md += fmt::format("| {} | {:.1f} | {:.1f} | {:.1f} | {} | {:.1e} | {:.1e} | {:.1e} |\n",
                              name, core::median(us_first), core::median(us_slab),
                              core::median(total), t.steps,
                              rel(t.peak_transmitted_force, ref.peak_transmitted_force),
                              rel(t.time_to_peak_transmitted, ref.time_to_peak_transmitted),
                              rel(rough.peak_transmitted_force, ref.peak_transmitted_force));
        } catch (const std::exception& e) {
            md += fmt::format("| {} | refused: {} | | | | | | |\n", name, e.what());
        }
    }
    md += finite_cushion_section(cases, repeat, doublings);
    fmt::print("{}", md);
    if (!out_file.empty())
        files::write_file_atomically(out_file, md);
    return 0;
}
