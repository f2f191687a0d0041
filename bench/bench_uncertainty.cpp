// Monte Carlo throughput: samples of the analytical model per second, for the
// [uncertainty] examples, at the Monte Carlo's default rtol = 1e-6 and at the model's
// default 1e-10, on 1 thread and on all cores (median of repeated runs). Also checks
// that the fingerprint of the samples is the same for every thread count. --compare N:
// instead, the per-sample error of the Monte Carlo's events located to rtol against
// round-off, on N samples. --compare N --dump FILE: this build's N samples into FILE;
// --compare N --against FILE: this build's N samples against those of FILE (written by
// another build: a change that is not bit-identical, measured against the old way).
// --edge-share-per-step 0|1: the finite cushion's subsonic edge's share once a step or twice
// (MonteCarloSettings::edge_share_per_step; default: the Monte Carlo's, once).
//   bench_uncertainty [--samples N] [--repeat R] [--slab S] [--rtol X] [--threads J]
//                     [--edge-share-per-step 0|1]
//                     [--compare N [--dump FILE] [--against FILE]] [--out FILE.md] CASE.toml...
#include "rockshed/core/parallel.hpp"
#include "rockshed/core/statistics.hpp"
#include "rockshed/core/uncertainty.hpp"
#include "rockshed/files/output_file.hpp"
#include "rockshed/input/case_file.hpp"
#include "rockshed/input/speed_error_scenes.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace {

std::string machine() {
    return fmt::format("{}, flags \"{}\"", rockshed::input::machine_description(),
                       ROCKSHED_BENCH_FLAGS);
}

// The machine is shared: the load average says how much of it the run had.
std::string load_average() {
    std::ifstream in("/proc/loadavg");
    std::string one, five, fifteen;
    in >> one >> five >> fifteen;
    return one.empty() ? "unknown" : one + " " + five + " " + fifteen;
}

/// Per-sample relative differences of one output, fast against reference: max and median.
struct OutputError {
    const char* name;
    std::vector<double> fast, reference;
};

std::string error_row(OutputError& e, const rockshed::core::MonteCarloSettings& settings) {
    std::vector<double> rel;
    double worst = 0.0;
    for (std::size_t i = 0; i < e.fast.size(); ++i) {
        rel.push_back(std::abs(e.fast[i] - e.reference[i]) / std::abs(e.reference[i]));
        worst = std::max(worst, rel.back());
    }
    const double median = rockshed::core::median(rel);
    const auto f = rockshed::core::summarize(e.fast, settings.probabilities, settings.confidence);
    const auto r =
        rockshed::core::summarize(e.reference, settings.probabilities, settings.confidence);
    std::string quantiles;
    for (std::size_t q = 0; q < f.quantiles.size(); ++q)
        quantiles +=
            fmt::format("{}{:.1e}", q ? ", " : "",
                        (f.quantiles[q].value - r.quantiles[q].value) / r.quantiles[q].value);
    // The sampling error of the mean of 1e6 samples: s / sqrt(1e6), relative to the mean.
    return fmt::format("| {} | {} | {:.1e} | {:.1e} | {:.1e} | {} | {:.1e} |\n", e.name, rel.size(),
                       worst, median, (f.mean - r.mean) / r.mean, quantiles,
                       r.stddev / 1e3 / r.mean);
}

/// The outputs the comparisons look at, per sample (NaN where a sample has none).
constexpr std::size_t compared_outputs = 7;
constexpr std::array<const char*, compared_outputs> compared_names = {
    "first-wave F_f",     "first-wave S",     "first-wave duration", "transmitted F_t",
    "finite-cushion F_f", "finite-cushion S", "finite-cushion F_t"};
using SampleValues = std::vector<std::array<double, compared_outputs>>;

SampleValues sample_values(const rockshed::core::MonteCarloResult& res) {
    SampleValues out;
    const double none = std::numeric_limits<double>::quiet_NaN();
    for (const auto& o : res.outputs) {
        const auto& fc = o.finite_cushion;
        out.push_back({o.peak_force, o.penetration, o.first_wave_duration,
                       o.peak_transmitted_force.value_or(none), fc ? fc->peak_block_force : none,
                       fc ? fc->penetration : none, fc ? fc->peak_transmitted_force : none});
    }
    return out;
}

/// The table of per-sample differences, `fast` against `reference` (the same samples).
std::string error_table(const std::string& title, const SampleValues& fast,
                        const SampleValues& reference,
                        const rockshed::core::MonteCarloSettings& settings) {
    std::vector<OutputError> out;
    for (const char* name : compared_names)
        out.push_back({name, {}, {}});
    for (std::size_t i = 0; i < std::min(fast.size(), reference.size()); ++i)
        for (std::size_t k = 0; k < compared_outputs; ++k)
            if (!std::isnan(fast[i][k]) && !std::isnan(reference[i][k]))
                out[k].fast.push_back(fast[i][k]), out[k].reference.push_back(reference[i][k]);
    std::string md = fmt::format(
        "\n{} (relative differences; the mean's sampling error is that of 1e6 samples, "
        "s/(1000 mean)).\n\n| output | samples | max per sample | median per sample | mean | "
        "quantiles {} | sampling error of the mean (1e6) |\n|---|---:|---:|---:|---:|---|---:|\n",
        title, fmt::join(settings.probabilities, "/"));
    for (auto& e : out)
        if (e.fast.size() >= 2)
            md += error_row(e, settings);
    return md;
}

/// --edge-share-per-step: 0 or 1, −1 when not given (the Monte Carlo's default).
int edge_share_per_step = -1;

/// The case's Monte Carlo settings with --edge-share-per-step applied.
rockshed::core::MonteCarloSettings bench_settings(const rockshed::input::CaseFile& study) {
    auto s = study.uncertainty->settings;
    if (edge_share_per_step >= 0)
        s.edge_share_per_step = edge_share_per_step == 1;
    return s;
}

/// The case's Monte Carlo on `samples` samples, every sample kept.
rockshed::core::MonteCarloResult run_kept(const rockshed::input::CaseFile& study,
                                          std::size_t samples, bool events_to_rtol) {
    auto s = bench_settings(study);
    s.samples = samples;
    s.keep_samples = true;
    s.events_to_rtol = events_to_rtol;
    return rockshed::core::run_monte_carlo(study.model->impact_model, study.model->shape,
                                           study.uncertainty->solver, study.uncertainty->inputs, s);
}

/// The Monte Carlo's faster settings against the full-accuracy ones on the same samples:
/// events located to rtol (MonteCarloSettings::events_to_rtol) against round-off.
std::string compare_events(const rockshed::input::CaseFile& study, const std::string& file,
                           std::size_t samples) {
    const auto fast = run_kept(study, samples, true), reference = run_kept(study, samples, false);
    return error_table(fmt::format("{}: {} samples, events located to rtol = {:g} against "
                                   "round-off",
                                   file, samples, study.uncertainty->solver.rtol),
                       sample_values(fast), sample_values(reference), study.uncertainty->settings);
}

/// Another build's samples against this one's: `--dump FILE` writes this build's (hex
/// floats, one sample a line), `--against FILE` compares this build with such a file.
void dump_samples(const SampleValues& values, const std::string& file) {
    std::string text;
    for (const auto& row : values) {
        for (std::size_t k = 0; k < compared_outputs; ++k)
            text += fmt::format("{}{:a}", k ? " " : "", row[k]);
        text += "\n";
    }
    rockshed::files::write_file_atomically(file, text);
}

SampleValues read_samples(const std::string& file) {
    std::ifstream in(file);
    SampleValues out;
    std::string word;
    std::array<double, compared_outputs> row{};
    std::size_t k = 0;
    while (in >> word) {
        row[k] = std::strtod(word.c_str(), nullptr); // hex floats and nan, exactly
        if (++k == compared_outputs)
            out.push_back(row), k = 0;
    }
    return out;
}

} // namespace

int main(int argc, char** argv) {
    std::size_t samples = 1000000;
    int repeat = 3;
    std::string out_file, only_slab;
    double only_rtol = 0.0;    // 0: both rtol values
    unsigned only_threads = 0; // 0: 1 thread and all cores
    std::size_t compare_samples = 0;
    std::string dump_file, against_file; // another build's samples: --dump, --against
    std::vector<std::string> cases;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--samples" && i + 1 < argc)
            samples = std::stoul(argv[++i]);
        else if (a == "--repeat" && i + 1 < argc)
            repeat = std::stoi(argv[++i]);
        else if (a == "--out" && i + 1 < argc)
            out_file = argv[++i];
        else if (a == "--compare" && i + 1 < argc)
            compare_samples = std::stoul(argv[++i]); // the error of the faster settings
        else if (a == "--dump" && i + 1 < argc)
            dump_file = argv[++i];
        else if (a == "--against" && i + 1 < argc)
            against_file = argv[++i];
        else if (a == "--rtol" && i + 1 < argc)
            only_rtol = std::stod(argv[++i]);
        else if (a == "--threads" && i + 1 < argc)
            only_threads = static_cast<unsigned>(std::stoul(argv[++i]));
        else if (a == "--edge-share-per-step" && i + 1 < argc)
            edge_share_per_step = std::stoi(argv[++i]) != 0 ? 1 : 0;
        else if (a == "--slab" && i + 1 < argc)
            only_slab = argv[++i]; // one of the slab models' names below
        else
            cases.push_back(a);
    }
    if (cases.empty() || repeat < 1) {
        fmt::print(
            stderr,
            "usage: bench_uncertainty [--samples N] [--repeat R] [--slab transmitted|'finite "
            "cushion'|both] [--rtol 1e-6|1e-10] [--threads 1|ALL] [--edge-share-per-step 0|1] "
            "[--compare N [--dump FILE] "
            "[--against FILE]] [--out FILE.md] "
            "CASE.toml...\n");
        return 2;
    }
    const unsigned all = rockshed::core::default_jobs();
    std::string md = "# Monte Carlo: samples of the analytical model per second\n\n";
    md += fmt::format(
        "Machine: {}. {} samples per run, median of {} runs per cell (wall clock, whole "
        "`run_monte_carlo`: sampling, model, statistics; CPU time summed over its threads). Load "
        "average when started: {}.\n\n",
        machine(), samples, repeat, load_average());
    md += "| case | slab model | rtol | threads | wall s per run | samples/s (wall) | CPU µs per "
          "sample | fingerprint |\n"
          "|---|---|---:|---:|---:|---:|---:|---|\n";
    bool consistent = true;
    for (const auto& file : cases) {
        const rockshed::input::CaseFile study =
            rockshed::input::read_case_file(file, {.sweep = true, .uncertainty = true});
        if (!study.uncertainty) {
            fmt::print(stderr, "{}: no [uncertainty] table\n", file);
            return 1;
        }
        if (compare_samples > 0 && (!dump_file.empty() || !against_file.empty())) {
            const SampleValues mine = sample_values(run_kept(study, compare_samples, true));
            if (!dump_file.empty())
                dump_samples(mine, dump_file);
            if (!against_file.empty())
                fmt::print("{}", error_table(fmt::format("{}: {} samples, this build against {}",
                                                         file, compare_samples, against_file),
                                             mine, read_samples(against_file),
                                             study.uncertainty->settings));
            continue;
        }
        if (compare_samples > 0) {
            fmt::print("{}", compare_events(study, file, compare_samples));
            continue;
        }
        // The slab models a sample runs: the transmitted-force model (as before), the finite
        // cushion (its F_t), both.
        struct SlabModels {
            const char* name;
            bool transmitted, finite;
        };
        for (const SlabModels slab :
             {SlabModels{"transmitted", true, false}, SlabModels{"finite cushion", false, true},
              SlabModels{"both", true, true}})
            for (const double rtol : {1e-6, 1e-10}) {
                if ((rtol == 1e-10 && slab.finite && !slab.transmitted) ||
                    (!only_slab.empty() && only_slab != slab.name) ||
                    (only_rtol > 0.0 && only_rtol != rtol))
                    continue; // the Monte Carlo's rtol is 1e-6; 1e-10 shown for the others
                std::uint64_t reference = 0;
                for (const unsigned jobs : {1u, all}) {
                    if ((jobs == all && all == 1) || (only_threads > 0 && only_threads != jobs))
                        continue;
                    auto settings = bench_settings(study);
                    settings.samples = samples;
                    settings.jobs = jobs;
                    settings.transmitted_force = slab.transmitted;
                    settings.finite_cushion = slab.finite;
                    auto solver = study.uncertainty->solver;
                    solver.rtol = rtol;
                    std::vector<double> times, cpu;
                    std::uint64_t fp = 0;
                    for (int r = 0; r < repeat; ++r) {
                        const std::clock_t c0 =
                            std::clock(); // CPU time of all threads of the process
                        const auto t0 = std::chrono::steady_clock::now();
                        const auto res = rockshed::core::run_monte_carlo(
                            study.model->impact_model, study.model->shape, solver,
                            study.uncertainty->inputs, settings);
                        times.push_back(
                            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0)
                                .count());
                        cpu.push_back(static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
                        fp = res.fingerprint ^ res.finite_cushion_fingerprint;
                    }
                    if (jobs == 1 || only_threads > 0)
                        reference = fp; // one thread count asked: nothing to compare with
                    consistent = consistent && fp == reference;
                    const double t = rockshed::core::median(times);
                    const double rate = static_cast<double>(samples) / t;
                    md += fmt::format(
                        "| {} | {} | {:g} | {} | {:.2f} | {:.0f} | {:.2f} | {:016x} |\n", file,
                        slab.name, rtol, jobs, t, rate,
                        1e6 * rockshed::core::median(cpu) / static_cast<double>(samples), fp);
                    fmt::print(stderr, "{} {} rtol {:g} threads {}: {:.2f} s, {:.0f} samples/s\n",
                               file, slab.name, rtol, jobs, t, rate);
                }
            }
    }
    if (compare_samples > 0)
        return 0; // the error tables only (printed above)
    md +=
        fmt::format("\nFingerprints equal across thread counts: {}.\n", consistent ? "yes" : "NO");
    if (out_file.empty())
        fmt::print("{}", md);
    else
        rockshed::files::write_file_atomically(out_file, md);
    return consistent ? 0 : 1;
}
