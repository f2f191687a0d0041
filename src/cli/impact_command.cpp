// rockshed impact CASE.toml: the analytical model (seed paper Sect. 5.1) on one case.
#include "commands.hpp"

#include "rockshed/core/impact_model.hpp"
#include "rockshed/core/slab_pressure.hpp"
#include "rockshed/input/case.hpp"
#include "rockshed/input/case_file.hpp"
#include "rockshed/report/figures.hpp"
#include "rockshed/report/finite_cushion_report.hpp"
#include "rockshed/report/report.hpp"
#include "rockshed/studies/comparison.hpp"

namespace rockshed::cli {

namespace {

struct ImpactOptions {
    std::string case_file;
    report::ReportFormat format = report::ReportFormat::Text;
    std::string waveform_file;      ///< waveform CSV (SI), optional
    std::string output_file;        ///< report file instead of stdout, optional
    std::string plot_file;          ///< figure (.svg, .png, .pdf), optional
    std::string slab_pressure_file; ///< p(r, t) of the finite cushion as CSV (SI), optional
};

// The finite cushion's p(r, t) every 0.5 ms (the DEM's sampling, seed paper Sect. 2.3)
// on 41 radii (core::slab_pressure_radii).
std::string slab_pressure(const input::Case& c, const core::FiniteCushionResult& fc) {
    const core::FiniteCushionConstants k =
        core::calibrated_finite_cushion_constants(c.impact_model.block.dimension);
    const core::SlabPressureHistory h = core::slab_pressure_history(
        c.impact_model, k, fc, core::slab_pressure_radii(c.impact_model, k), 5.0e-4);
    return report::slab_pressure_csv(c, h, fc);
}

void run_impact(const ImpactOptions& opt) {
    // The [sweep] and [uncertainty] of the case are read too (and refused when wrong),
    // though impact runs the base case only: a typo there is not left for batch to find.
    const input::Case c =
        *input::read_case_file(opt.case_file, {.sweep = true, .uncertainty = true}).model;
    const core::ImpactResult result = core::simulate_impact(c.impact_model, c.solver);
    const std::optional<core::TransmissionResult> slab =
        core::slab_load(c.impact_model, result.summary);
    const bool pressure = !opt.slab_pressure_file.empty();
    const std::optional<core::FiniteCushionResult> finite =
        studies::finite_cushion_of(c.impact_model, result.summary, pressure);
    if (pressure && !finite)
        throw std::invalid_argument("--slab-pressure: the finite cushion needs the cushion "
                                    "thickness T ([cushion] thickness)");
    // Everything is rendered before anything is written, and the report, the waveform
    // and the figure are committed together or none.
    files::OutputSet outputs;
    if (!opt.waveform_file.empty())
        outputs.add(opt.waveform_file, report::waveform_csv(result, slab), "--waveform");
    if (!opt.plot_file.empty())
        add_figure(outputs, report::impact_figure(c, result, slab), opt.plot_file);
    if (pressure)
        outputs.add(opt.slab_pressure_file, slab_pressure(c, *finite), "--slab-pressure");
    outputs.add(opt.output_file, report::impact_report(c, result, opt.format, ROCKSHED_VERSION,
                                                       slab, case_wave_speed_ends(c), finite));
    outputs.commit();
}

} // namespace

void setup_impact(CLI::App& app) {
    auto opt = std::make_shared<ImpactOptions>();
    CLI::App* sub = app.add_subcommand(
        "impact", "Impact-force waveform of the analytical model for a case file");
    sub->add_option("case", opt->case_file, "case file (TOML, SI units)")
        ->required()
        ->check(CLI::ExistingFile);
    add_format_option(*sub, opt->format);
    sub->add_option("-w,--waveform", opt->waveform_file,
                    "write the waveform as CSV (SI units) to this file")
        ->check(output_path());
    sub->add_option("-o,--output", opt->output_file,
                    "write the report to this file instead of stdout")
        ->check(output_path());
    sub->add_option("-p,--plot", opt->plot_file,
                    "draw force, penetration and velocity against time (.svg, .png, .pdf)")
        ->check(output_path());
    sub->add_option("--slab-pressure", opt->slab_pressure_file,
                    "write the pressure on the slab p(r, t) of the finite cushion as CSV (SI: "
                    "t_s, r_m (2D: x_m), p_Pa) to this file, for a slab model")
        ->check(output_path());
    sub->callback([opt] { run_impact(*opt); });
}

} // namespace rockshed::cli
