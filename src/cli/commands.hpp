#pragma once
// Each subcommand lives in its own file and registers itself on the app:
// setup_x(app) adds the subcommand, its options and a callback that runs it.
// Callbacks throw on failure; main() turns that into one line on stderr and exit 1.
#include "number_option.hpp"
#include "rockshed/core/uncertainty.hpp"
#include "rockshed/files/file_name.hpp"
#include "rockshed/files/output_file.hpp"
#include "rockshed/input/case.hpp"
#include "rockshed/input/study.hpp"
#include "rockshed/plot/figure.hpp"
#include "rockshed/report/report_format.hpp"
#include "rockshed/studies/batch.hpp"

#include <CLI/CLI.hpp>

#include <fmt/format.h>

#include <cstdio>
#include <optional>
#include <string>
#include <utility>

namespace rockshed::cli {

void setup_impact(CLI::App& app);     // impact_command.cpp
void setup_list(CLI::App& app);       // list_command.cpp
void setup_wave_speed(CLI::App& app); // wave_speed_command.cpp
void setup_compare(CLI::App& app);    // compare_command.cpp
void setup_dem(CLI::App& app);        // dem_command.cpp: `dem pack`, `dem bench`
void setup_dem_runs(CLI::App& app);   // dem_runs_command.cpp: `dem impact`, `dem calibrate`
void setup_dem_lammps(CLI::App& app); // dem_lammps_command.cpp: `dem export`, `dem import`
void setup_check(CLI::App& app);      // check_command.cpp
void setup_batch(CLI::App& app);      // batch_command.cpp: `batch`, `uncertainty`
void setup_report(CLI::App& app);     // report_command.cpp
void setup_bench(CLI::App& app);      // bench_command.cpp

/// The Monte Carlo of a case's [uncertainty] (uncertainty and report; batch_command.cpp): a
/// sample the model refuses is an InputError at the [uncertainty] table, whose
/// distributions drew it.
core::MonteCarloResult run_case_monte_carlo(const input::Case& model,
                                            const input::UncertaintyStudy& mc);

/// A case whose Vσ comes from a regression: the model at both ends of its 95 % prediction
/// interval (studies::wave_speed_ends), for impact, compare and report; none otherwise.
inline std::optional<studies::WaveSpeedEnds> case_wave_speed_ends(const input::Case& c) {
    const auto interval = input::wave_speed_interval(c);
    if (!interval)
        return std::nullopt;
    return studies::wave_speed_ends(c.impact_model, c.solver, interval->first, interval->second);
}

/// The -f,--format option of every subcommand that writes a report, from the table of
/// formats (report/report_format.hpp); the default is text.
inline CLI::Option* add_format_option(CLI::App& sub, report::ReportFormat& format) {
    std::string help = "report format:";
    for (const auto& e : report::report_format_table())
        help += std::string(e.format == report::ReportFormat::Text ? " " : "; ") +
                std::string(e.keyword) + " (" + std::string(e.description) + ")";
    return sub
        .add_option_function<std::string>(
            "-f,--format",
            [&format](const std::string& k) { format = report::parse_report_format(k); }, help)
        ->check(CLI::IsMember(report::report_format_keywords()))
        ->default_str("text");
}

/// The check of every option that names an output file or folder: an empty name is
/// refused (it would mean standard output, or no output at all, unseen); "-" is standard
/// output where a report may go there.
inline CLI::Validator output_path() {
    return CLI::Validator(
        [](std::string& path) -> std::string {
            return path.empty() ? "an empty file name (give a path, or - for standard output)" : "";
        },
        "PATH");
}

/// `line` with every control character but its final newline written as \xNN
/// (files::printable): a file name or a message that holds a newline, an escape sequence
/// or a NUL stays one line of text on the terminal.
inline std::string escape_controls(const std::string& line) {
    const bool final_newline = !line.empty() && line.back() == '\n';
    return files::printable(
               std::string_view(line).substr(0, line.size() - (final_newline ? 1 : 0))) +
           (final_newline ? "\n" : "");
}

/// One line on standard error (an error, a warning, progress), its control characters
/// escaped. A write that fails (stderr closed, /dev/full) is ignored quietly: the exit
/// status still tells.
template <class... Args> void print_stderr(fmt::format_string<Args...> format, Args&&... args) {
    const std::string text = escape_controls(fmt::format(format, std::forward<Args>(args)...));
    if (std::fwrite(text.data(), 1, text.size(), stderr) != text.size() || std::fflush(stderr) != 0)
        std::clearerr(stderr);
}

/// Prints `content` to stdout, or writes it atomically to `path` if not empty: a set of
/// one output (files/output_file.hpp).
void emit(const std::string& content, const std::string& path);

/// Stages the figure in the format `path` names (.svg, .png, .pdf) in `outputs`.
void add_figure(files::OutputSet& outputs, const plot::Figure& figure, const std::string& path);

} // namespace rockshed::cli
