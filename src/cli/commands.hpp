#pragma once
// Each subcommand lives in its own file and registers itself on the app:
// setup_x(app) adds the subcommand, its options and a callback that runs it.
// Callbacks throw on failure; main() turns that into one line on stderr and exit 1.
#include <CLI/CLI.hpp>

namespace rockshed::cli {

void setup_impact(CLI::App& app);     // impact_command.cpp   (issue 2)
void setup_list(CLI::App& app);       // list_command.cpp     (issue 2)
void setup_wave_speed(CLI::App& app); // wave_speed_command.cpp (issue 3)
void setup_compare(CLI::App& app);    // compare_command.cpp  (issue 3)
void setup_dem(CLI::App& app);        // dem_command.cpp      (issue 4; dem impact/calibrate: issue 5)
void setup_dem_runs(CLI::App& app);   // dem_runs_command.cpp: `dem impact`, `dem calibrate` (issue 5)
void setup_check(CLI::App& app);      // check_command.cpp    (issue 5)
void setup_batch(CLI::App& app);      // batch_command.cpp    (issue 6)
void setup_report(CLI::App& app);     // report_command.cpp   (issue 6)
void setup_bench(CLI::App& app);      // bench_command.cpp    (issue 6)

/// The report formats every subcommand offers.
inline const std::vector<std::string>& report_formats() {
    static const std::vector<std::string> formats{"text", "markdown", "csv", "json"};
    return formats;
}

/// Prints `content` to stdout, or writes it atomically to `path` if not empty.
void emit(const std::string& content, const std::string& path);

} // namespace rockshed::cli
