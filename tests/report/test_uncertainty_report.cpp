// The Monte Carlo report from hand-built results: the statistics with their sampling
// error, the probabilities, the samples CSV; NaN and a study without [uncertainty] refused.
#include "rockshed/report/study_report.hpp"

#include "report_fixtures.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/input/case_file.hpp"
#include "rockshed/input/study.hpp"
#include "rockshed/input/toml_reader.hpp"

#include <doctest/doctest.h>

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <string>
#include <vector>

using namespace rockshed;
using report::ReportFormat;

namespace {

using test::has;

input::CaseFile mc_study() {
    input::UncertaintyStudy u;
    u.settings.samples = 1000;
    u.settings.seed = 3;
    u.solver.rtol = 1e-6;
    u.described = {{"mass", "normal(mean 2000, std 100) kg", 2000.0, 100.0},
                   {"wave_speed", "regression on Dc", std::nullopt, std::nullopt}};
    input::CaseFile study;
    study.model = test::flat_case();
    study.file = study.model->file;
    study.uncertainty = u;
    return study;
}

core::SampleStatistics stats(double mean) {
    core::SampleStatistics s;
    s.count = 1000;
    s.mean = mean;
    s.stddev = 0.1 * mean;
    s.mean_standard_error = 0.1 * mean / 31.6;
    s.stddev_standard_error = 0.01 * mean;
    s.min = 0.5 * mean;
    s.max = 1.5 * mean;
    s.quantiles = {{0.05, 0.8 * mean, 0.79 * mean, 0.81 * mean},
                   {0.5, mean, 0.99 * mean, 1.01 * mean}};
    return s;
}

core::MonteCarloResult mc_result() {
    core::MonteCarloResult r;
    r.samples = 1000;
    r.seed = 3;
    r.peak_force = stats(3.7e6);
    r.penetration = stats(0.32);
    r.first_wave_duration = stats(0.05);
    r.fingerprint = 0xabcdef0123456789ULL;
    return r;
}

} // namespace

TEST_SUITE("report/uncertainty_report") {

    TEST_CASE(
        "Monte Carlo text: the method, the inputs, the statistics with their sampling error") {
        const std::string text =
            report::uncertainty_report(mc_study(), mc_result(), ReportFormat::Text, "9.9");
        CHECK(has(text, "1000 samples, seed 3, adaptive rtol = 1e-06; quantile intervals at 95 %"));
        CHECK(has(text, "normal(mean 2000, std 100) kg"));
        CHECK(has(text, "peak force [kN/m]"));
        CHECK(has(text, "3700.00 ± 11.71")); // one decimal more than a single run
        CHECK(has(text, "5 % quantile [95 % interval]"));
        // 4 significant figures, the interval to the same decimals.
        CHECK(has(text, "2960 [2923, 2997]"));
        CHECK(has(text, "abcdef0123456789"));
        CHECK_FALSE(has(text, "truncated distributions")); // nothing was redrawn
    }

    TEST_CASE(
        "Monte Carlo CSV: a row per quantity, JSON: results per quantity with the quantiles") {
        const std::string csv =
            report::uncertainty_report(mc_study(), mc_result(), ReportFormat::Csv, "9.9");
        CHECK(csv.rfind("quantity,samples,mean,mean_standard_error,std,std_standard_error,min,max,"
                        "kurtosis,heavy_tailed,q5,q5_low,q5_high,"
                        "q50,q50_low,q50_high,count,wilson_low,wilson_high\npeak_force_N,1000,"
                        "3700000,",
                        0) == 0);
        const std::string json =
            report::uncertainty_report(mc_study(), mc_result(), ReportFormat::Json, "9.9");
        CHECK(has(json, "\"seed\": 3,\n  \"confidence\": 0.95,\n  \"slab_models\": \"both\",\n  "
                        "\"integrator\": \"adaptive\",\n  \"rtol\": 1e-06,"));
        CHECK(has(
            json,
            "\"parameter\": \"wave_speed\",\n      \"distribution\": \"regression on Dc\"\n    }"));
        CHECK(has(json, "\"results\": {\n    \"peak_force_N\": {\n      \"mean\": 3700000,"));
        CHECK(has(json, "\"probability\": 0.05,\n          \"value\": 2960000,"));
        CHECK(has(json, "\"fingerprint\": \"abcdef0123456789\""));
    }

    TEST_CASE("Monte Carlo: redrawn inputs are said, NaN refused, a study without [uncertainty] "
              "refused") {
        core::MonteCarloResult r = mc_result();
        r.rejected_draws = 10;
        CHECK(has(report::uncertainty_report(mc_study(), r, ReportFormat::Text, "9.9"),
                  "truncated distributions"));
        r.penetration.max = std::numeric_limits<double>::infinity();
        for (const auto& e : report::report_format_table())
            CHECK_THROWS_AS(report::uncertainty_report(mc_study(), r, e.format, "9.9"),
                            std::runtime_error);
        input::CaseFile none = mc_study();
        none.uncertainty.reset();
        CHECK_THROWS_AS(report::uncertainty_report(none, mc_result(), ReportFormat::Text, "9.9"),
                        std::invalid_argument);
    }

    TEST_CASE("Monte Carlo: a heavy-tailed output is flagged and given by its quantiles only") {
        core::MonteCarloResult r = mc_result();
        r.penetration.kurtosis = 662.0;
        r.penetration.heavy_tailed = true;
        const std::string text =
            report::uncertainty_report(mc_study(), r, ReportFormat::Text, "9.9");
        CHECK(has(text, "3700.00 ± 11.71")); // the force is not heavy-tailed
        CHECK(has(text, "heavy-tailed: quote the quantiles"));
        CHECK_FALSE(has(text, "0.32000 ± ")); // no mean of the penetration
        CHECK(
            has(text, "! penetration at the end of the wave is heavy-tailed (kurtosis 662 > 20)"));
        CHECK(has(report::uncertainty_report(mc_study(), r, ReportFormat::Json, "9.9"),
                  "\"kurtosis\": 662,\n      \"heavy_tailed\": true"));
        CHECK(
            has(report::uncertainty_report(mc_study(), r, ReportFormat::Csv, "9.9"), "662,true,"));
    }

    TEST_CASE("Monte Carlo: the probabilities of reaching T/2 and T in every format") {
        core::MonteCarloResult r = mc_result();
        r.p_penetration_over_half_thickness = core::wilson_interval(40, 1000, 0.95);
        r.p_penetration_over_thickness = core::wilson_interval(0, 1000, 0.95);
        const auto& half = *r.p_penetration_over_half_thickness;
        const std::string text =
            report::uncertainty_report(mc_study(), r, ReportFormat::Text, "9.9");
        CHECK(has(text, "(95 % Wilson intervals)"));
        CHECK(has(text, fmt::format("penetration S > T/2                                  40  "
                                    "           4.00     {:.2f}      {:.2f}",
                                    100.0 * half.low, 100.0 * half.high)));
        CHECK_FALSE(has(text, "penetrate deeper than the cushion")); // no sample did
        const std::string md =
            report::uncertainty_report(mc_study(), r, ReportFormat::Markdown, "9.9");
        CHECK(has(md, "| penetration S > T (the block reaches the slab) | 0 | 0.00 | 0.00 |"));
        const std::string json =
            report::uncertainty_report(mc_study(), r, ReportFormat::Json, "9.9");
        CHECK(has(json, "\"key\": \"p_penetration_over_thickness\",\n      \"count\": 0,\n      "
                        "\"probability\": 0,\n      \"interval_low\": 0,"));
        const std::string csv = report::uncertainty_report(mc_study(), r, ReportFormat::Csv, "9.9");
        CHECK(has(csv, "\np_penetration_over_half_thickness,1000,0.04,"));
        CHECK(has(csv, fmt::format(",40,{},{}\n", report::format_exact(half.low, "wilson_low"),
                                   report::format_exact(half.high, "wilson_high"))));
        // Without a thickness there is no probability, and no table.
        CHECK_FALSE(
            has(report::uncertainty_report(mc_study(), mc_result(), ReportFormat::Text, "9.9"),
                "Wilson"));
    }

    TEST_CASE(
        "Monte Carlo: F_t quantiles among samples that reach the slab say so, never a number") {
        core::MonteCarloResult r = mc_result();
        core::SampleStatistics ft = stats(2.0e6);
        ft.count = 900;
        ft.quantiles[1].exceeded = true; // the median ranks among the 100 that reach the slab
        ft.quantiles[1].high_exceeded = true;
        ft.quantiles[0].high_exceeded = true;
        r.peak_transmitted_force = ft;
        r.samples_reaching_slab = 100;
        r.p_reach_slab = core::wilson_interval(100, 1000, 0.95);
        const std::string text =
            report::uncertainty_report(mc_study(), r, ReportFormat::Text, "9.9");
        CHECK(has(text, "block reaches the slab [1980, block reaches the slab]"));
        CHECK(has(text, "1600 [1580, block reaches the slab]"));
        CHECK(has(text, "the block reaches the slab in the slab-load run (no bounded F_t)"));
        CHECK(has(text, fmt::format("! 100 samples (10 %, 95 % interval [{:.3g}, {:.3g}] %) have a "
                                    "block that reaches the slab",
                                    100.0 * r.p_reach_slab->low, 100.0 * r.p_reach_slab->high)));
        const std::string json =
            report::uncertainty_report(mc_study(), r, ReportFormat::Json, "9.9");
        CHECK(has(json, "\"probability\": 0.5,\n          \"value\": null,"));
        CHECK(has(json, "\"exceeded\": true"));
        CHECK(has(json, "\"key\": \"p_reach_slab\",\n      \"count\": 100,"));
    }

    TEST_CASE("Monte Carlo: the samples as CSV, a row per sample with its inputs") {
        input::CaseFile study = mc_study();
        study.uncertainty->inputs.inputs.push_back(
            {core::StudyParameter::Mass, core::Distribution::normal(2000.0, 100.0)});
        core::MonteCarloResult r = mc_result();
        r.samples = 2;
        core::SampleOutput o;
        o.peak_force = 3.5e6;
        o.penetration = 0.3;
        o.first_wave_duration = 0.05;
        o.inputs = {1990.5};
        o.wave_speed = 98.3;
        o.impact_velocity = 28.0;
        o.thickness = 0.9;
        r.outputs = {o, o};
        r.outputs[1].warned = true;
        r.outputs[1].peak_transmitted_force = 6.0e6; // the first has none (e.g. on the slab)
        const std::string csv = report::uncertainty_samples_csv(study, r);
        CHECK(csv == "sample,mass_kg,model_wave_speed_m_s,model_impact_velocity_m_s,"
                     "model_thickness_m,peak_force_N,"
                     "max_penetration_m,first_wave_duration_s,peak_transmitted_force_N,"
                     "first_wave_complete,model_warning,extrapolated\n"
                     "0,1990.5,98.3,28,0.9,3500000,0.3,0.05,,true,false,false\n"
                     "1,1990.5,98.3,28,0.9,3500000,0.3,0.05,6000000,true,true,false\n");
        r.outputs.clear();
        CHECK_THROWS_AS(report::uncertainty_samples_csv(study, r), std::invalid_argument);
    }

    TEST_CASE("Monte Carlo samples CSV: a drawn Vσ and T and the values the model ran with are "
              "columns of their own names") {
        input::CaseFile study = mc_study();
        auto& in = study.uncertainty->inputs.inputs;
        in.push_back({core::StudyParameter::WaveSpeed, core::Distribution::normal(100.0, 5.0)});
        in.push_back({core::StudyParameter::Thickness, core::Distribution::normal(0.9, 0.05)});
        core::MonteCarloResult r = mc_result();
        r.samples = 1;
        core::SampleOutput o;
        o.inputs = {97.0, 0.93}; // the drawn Vσ and T
        o.wave_speed = 97.0;     // what the model ran with
        o.impact_velocity = 28.0;
        o.thickness = 0.93;
        r.outputs = {o};
        const std::string csv = report::uncertainty_samples_csv(study, r);
        const std::string header = csv.substr(0, csv.find('\n'));
        std::vector<std::string> names;
        for (std::size_t at = 0; at <= header.size();) {
            const std::size_t comma = std::min(header.find(',', at), header.size());
            names.push_back(header.substr(at, comma - at));
            at = comma + 1;
        }
        std::vector<std::string> sorted = names;
        std::sort(sorted.begin(), sorted.end());
        CHECK(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end()); // none twice
        const auto col = [&](const std::string& n) {
            return std::find(names.begin(), names.end(), n) - names.begin();
        };
        CHECK(col("wave_speed_m_s") == 1); // the drawn inputs first, under their keys
        CHECK(col("thickness_m") == 2);
        CHECK(col("model_wave_speed_m_s") == 3);
        CHECK(col("model_impact_velocity_m_s") == 4);
        CHECK(col("model_thickness_m") == 5);
    }

    TEST_CASE("a report of more than 2e6 Monte Carlo samples says why it has no figure") {
        // The bound itself keeps them (the figure is drawn), one more does not.
        CHECK(report::max_report_kept_samples == 2000000);
        CHECK(report::report_keeps_samples(2000000));
        CHECK(report::report_samples_note(2000000).empty());
        CHECK_FALSE(report::report_keeps_samples(2000001));
        CHECK(report::report_samples_note(2000001) ==
              "no histogram or exceedance curve: the page keeps at most 2000000 samples for "
              "them, the case has 2000001 (run uncertainty --samples FILE.csv for every sample)");
        CHECK(report::report_samples_note(10000000).find("the case has 10000000") !=
              std::string::npos);
    }

} // TEST_SUITE
