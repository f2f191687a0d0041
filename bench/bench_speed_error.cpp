// Speed against error on the fixed set of scenes, recorded in
// bench/results/speed_error.md and speed_error.svg:
//   - the paper's type-2 scene, 2D, with the DEM at 2×, 1× and ½× the paper's grain size;
//   - the standard 2 t weight, 3D, with the design formulas.
//   bench_speed_error [OUT_DIR] [CACHE_DIR]
#include "rockshed/files/output_file.hpp"
#include "rockshed/input/speed_error_scenes.hpp"
#include "rockshed/plot/figure.hpp"
#include "rockshed/report/speed_error.hpp"

#include <fmt/core.h>

#include <string>

int main(int argc, char** argv) {
    using namespace rockshed;
    const std::string out =
        argc > 1 ? argv[1] : std::string(ROCKSHED_SOURCE_DIR) + "/bench/results";
    const std::string cache_dir = argc > 2 ? argv[2] : "";
    const std::string examples = std::string(ROCKSHED_SOURCE_DIR) + "/examples/";
    const input::SpeedErrorScenes in = input::read_speed_error_scenes(
        {examples + "dem_paper_5_2_type2.toml", examples + "compare_standard_2t_weight.toml"}, true,
        cache_dir);
    studies::SpeedErrorSettings settings;
    settings.progress = [](const studies::SpeedErrorProgress& p) {
        fmt::print(stderr, "bench_speed_error: {}\n", report::speed_error_progress_line(p));
    };
    report::SpeedErrorReport result;
    result.table = studies::run_speed_error(in.scenes, settings);
    result.packings_from_cache = *in.packings_from_cache;
    const std::string md = report::format_speed_error(result, report::ReportFormat::Markdown,
                                                      input::machine_description());
    files::OutputSet outputs; // the three files of one run together or none
    outputs.add(out + "/speed_error.md", md);
    outputs.add(out + "/speed_error.csv",
                report::format_speed_error(result, report::ReportFormat::Csv, ""));
    outputs.add(out + "/speed_error.svg",
                plot::render(report::speed_error_figure(result.table), plot::Format::Svg));
    outputs.commit();
    fmt::print("{}", md);
    return 0;
}
