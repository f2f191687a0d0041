// rockshed wave-speed fit|table: the cushion's Vσ from its density (seed paper
// Sect. 5.3, Fig. 17).
#include "commands.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/input/data_table.hpp"
#include "rockshed/report/wave_speed_report.hpp"

#include <fmt/format.h>

#include <optional>
#include <string>

namespace rockshed::cli {

namespace {

struct FitOptions {
    std::string data;
    std::string material;
    std::string predictor = "Dr";
    std::optional<double> at; ///< query [%]
    bool allow_extrapolation = false;
    report::ReportFormat format = report::ReportFormat::Text;
    std::string output;
};

struct TableOptions {
    std::string data;
    report::ReportFormat format = report::ReportFormat::Text;
    std::string output;
};

void run_fit(const FitOptions& opt) {
    const input::DataTable table = input::DataTable::read(opt.data);
    report::WaveSpeedFitReport report;
    report.points =
        input::select_points(table, opt.material, input::parse_density_predictor(opt.predictor));
    report.fit = input::fit_points(report.points);
    if (opt.at) {
        try {
            report.prediction = core::predict(report.fit, *opt.at, opt.allow_extrapolation);
        } catch (const ParameterError& e) {
            throw std::runtime_error(
                fmt::format("--at: {} (use --allow-extrapolation to extrapolate)", e.what()));
        }
    }
    emit(report::format_wave_speed_fit(report, opt.format),
         opt.output); // formatted whole before anything is written
}

void run_table(const TableOptions& opt) {
    const input::DataTable table = input::DataTable::read(opt.data);
    emit(report::format_predictor_table(report::build_predictor_table(table), opt.format),
         opt.output);
}

} // namespace

void setup_wave_speed(CLI::App& app) {
    auto* cmd =
        app.add_subcommand("wave-speed", "Stress-wave velocity Vσ of the cushion from its density "
                                         "(seed paper Sect. 5.3, Fig. 17)");
    cmd->require_subcommand(1);

    auto fit_opt = std::make_shared<FitOptions>();
    auto* fit = cmd->add_subcommand(
        "fit", "Least-squares line of the measured Vσ on Dr or Dc for one material, "
               "with residuals and a 95 % prediction interval");
    fit->add_option("data", fit_opt->data,
                    "Data file (CSV, the layout of data/seed_paper_table2.csv)")
        ->required()
        ->check(CLI::ExistingFile);
    fit->add_option("--material", fit_opt->material,
                    "Material as in the data's material column "
                    "(case-insensitive), e.g. sand")
        ->required();
    fit->add_option("--predictor", fit_opt->predictor,
                    "Density measure: Dr (relative density, %) or "
                    "Dc (degree of compaction, %)")
        ->check(CLI::IsMember(input::density_predictor_keywords()))
        ->capture_default_str();
    fit->add_option("--at", fit_opt->at,
                    "Predictor value [%] at which to give Vσ and its prediction interval")
        ->check(number_in(0.0, 200.0, true, "%"));
    fit->add_flag("--allow-extrapolation", fit_opt->allow_extrapolation,
                  "Allow --at outside the data range (the output says it is extrapolated)");
    add_format_option(*fit, fit_opt->format);
    fit->add_option("-o,--output", fit_opt->output,
                    "Write the report to this file (atomically) instead of stdout")
        ->check(output_path());
    fit->callback([fit_opt] { run_fit(*fit_opt); });

    auto table_opt = std::make_shared<TableOptions>();
    auto* table = cmd->add_subcommand(
        "table", "How Dr and Dc each reproduce the paper's modified Vσ "
                 "(test, Dr, Dc, measured, modified, fitted by Dr, fitted by Dc)");
    table
        ->add_option("data", table_opt->data,
                     "Data file with modified_wave_speed_m_s (data/seed_paper_table2.csv)")
        ->required()
        ->check(CLI::ExistingFile);
    add_format_option(*table, table_opt->format);
    table
        ->add_option("-o,--output", table_opt->output,
                     "Write the report to this file (atomically) instead of stdout")
        ->check(output_path());
    table->callback([table_opt] { run_table(*table_opt); });
}

} // namespace rockshed::cli
