// Speed against error on the fixed set of scenes, recorded in
// bench/results/speed_error.md and speed_error.svg:
//   - the paper's type-2 scene, 2D, with the DEM at 2×, 1× and ½× the paper's grain size;
//   - the standard 2 t weight, 3D, with the design formulas.
//   bench_speed_error [OUT_DIR] [CACHE_DIR]
#include "rockshed/files/output_file.hpp"
#include "rockshed/report/speed_error.hpp"
#include "rockshed/plot/figure.hpp"

#include <fmt/core.h>

#include <string>

int main(int argc, char** argv) {
    using namespace rockshed;
    const std::string out = argc > 1 ? argv[1] : std::string(ROCKSHED_SOURCE_DIR) + "/bench/results";
    report::SpeedErrorOptions opt;
    if (argc > 2) opt.cache_dir = argv[2];
    opt.progress = [](const std::string& line) { fmt::print(stderr, "bench_speed_error: {}\n", line); };
    const std::string examples = std::string(ROCKSHED_SOURCE_DIR) + "/examples/";
    const report::SpeedErrorReport result = report::run_speed_error(
        {examples + "dem_paper_5_2_type2.toml", examples + "compare_standard_2t_weight.toml"}, opt);
    const std::string md =
        report::format_speed_error(result, report::ReportFormat::Markdown, report::machine_description());
    files::OutputSet outputs; // the three files of one run together or none
    outputs.add(out + "/speed_error.md", md);
    outputs.add(out + "/speed_error.csv", report::format_speed_error(result, report::ReportFormat::Csv, ""));
    outputs.add(out + "/speed_error.svg",
                plot::render(report::speed_error_figure(result.table), plot::Format::Svg));
    outputs.commit();
    fmt::print("{}", md);
    return 0;
}
