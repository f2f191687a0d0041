// The figures of the reports as data: axes in kN, ms, m; labels from the results and
// the case's settings.
#include "rockshed/report/figures.hpp"

#include "report_fixtures.hpp"

#include <doctest/doctest.h>

#include <memory>
#include <stdexcept>

using namespace rockshed;

TEST_SUITE("report/figures") {

    TEST_CASE("impact: force, penetration and velocity against time in kN/m, m, m/s and ms") {
        const core::ImpactResult r = test::model_result();
        const plot::Figure f = report::impact_figure(test::flat_case(), r);
        REQUIRE(f.panels.size() == 3);
        CHECK(f.title == "Flat block");
        CHECK(f.panels[0].title == "impact force on the block, peak 3707.1 kN/m at 4.53 ms");
        CHECK(f.panels[0].y_label == "force F [kN/m]");
        const auto& force = f.panels[0].series.at(0);
        REQUIRE(force.x.size() == r.waveform.size());
        CHECK(force.x[1] == doctest::Approx(1.0));   // 0.001 s
        CHECK(force.y[1] == doctest::Approx(480.0)); // 4.8e5 N/m
        CHECK(f.panels[1].series.at(0).y[1] == doctest::Approx(0.028));
        CHECK(report::impact_figure(test::flat_case(core::Dimension::Axisymmetric3D), r)
                  .panels[0]
                  .y_label == "force F [kN]");
    }

    TEST_CASE("compare: a bar per 3D peak force, a 2D model's force per metre is not drawn") {
        report::CompareReport c = test::compare_3d();
        c.rows[0].peak_force.reset(); // the model of a 2D case: per metre, not drawn
        c.rows[0].peak_force_per_m = 3.7e6;
        const plot::Figure f = report::compare_figure(c);
        REQUIRE(f.panels.at(0).bars.size() == 2);
        CHECK(f.panels[0].bars[1].label == "Labiouse [checked]");
        CHECK(f.panels[0].bars[1].value == doctest::Approx(938.0));
    }

    TEST_CASE("check: the DEM force labelled with the case's smoothing, one model curve per run") {
        input::DemRunCase c = test::dem_case();
        c.scene.average_window = 4.0e-3;
        c.scene.output_interval = 1.0e-3;
        studies::CheckResult r;
        r.calibration.mean_dem = test::dem_result();
        r.calibration.seeds = {1, 2, 3};
        studies::CheckRun run;
        run.kind = studies::CheckRunKind::LoadingFit;
        run.wave_speed = 122.04;
        run.model = test::model_result();
        r.runs = {run};
        const plot::Figure f = report::check_figure(c, r);
        REQUIRE(f.panels.size() == 2);
        REQUIRE(f.panels[0].series.size() == 2);
        CHECK(f.panels[0].series[0].label == "DEM, mean of 3 seeds (4 ms moving average)");
        CHECK(f.panels[0].series[0].y.at(0) == doctest::Approx(90.0)); // the average, 9e4 N/m
        CHECK(f.panels[0].series[1].label ==
              "model, Vσ = 122.0 m/s (loading (DEM, fit sigma = rho Vsigma v on the plateaus))");
    }

    TEST_CASE("batch: curves against the first swept input, one per value of the second") {
        const auto source = test::batch_case("flat.toml", core::Dimension::Plane2D);
        std::vector<studies::BatchRow> rows;
        for (const double mass : {1000.0, 2000.0})
            for (const double height : {10.0, 20.0}) {
                studies::BatchRow r;
                r.index = rows.size() + 1;
                r.source = source;
                r.varied = {{core::StudyParameter::Mass, mass},
                            {core::StudyParameter::Height, height}};
                r.summary = test::model_result().summary;
                r.summary->peak_force = mass * height;
                rows.push_back(r);
            }
        const plot::Figure f = report::batch_figure(rows);
        REQUIRE(f.panels.size() == 3);
        REQUIRE(f.panels[0].series.size() == 2);
        CHECK(f.panels[0].series[0].label == "height = 10 m");
        // The mass in t, as the reports show it (not kg ×10³ on the axis).
        CHECK(f.panels[0].series[0].x == std::vector<double>{1.0, 2.0});
        CHECK(f.panels[0].series[1].y[1] == doctest::Approx(40.0)); // 2000 kg × 20 m in kN
        CHECK(f.panels[0].x_label == "block mass M [t]");
        // The duration does not vary over the sweep (the fixture's): its panel says so.
        CHECK(f.panels[2].title == "first-wave duration — constant over the sweep");
        CHECK(f.panels[0].title == "peak impact force F_f");
        for (auto& r : rows)
            r.error = "failed";
        CHECK_THROWS_AS(report::batch_figure(rows), std::runtime_error);
    }

    TEST_CASE("batch: an extrapolated F_t and a block that reaches the slab are marked") {
        const auto source = test::batch_case("flat.toml", core::Dimension::Plane2D);
        std::vector<studies::BatchRow> rows;
        for (const double h : {10.0, 20.0, 30.0}) {
            studies::BatchRow r;
            r.index = rows.size() + 1;
            r.source = source;
            r.varied = {{core::StudyParameter::Height, h}};
            r.summary = test::model_result().summary;
            r.summary->penetration_at_end = 0.03 * h;
            core::TransmissionResult t;
            t.peak_transmitted_force = 1.0e5 * h;
            t.extrapolated = h == 20.0;
            t.valid = h != 30.0;
            r.slab = t;
            rows.push_back(r);
        }
        const plot::Figure f = report::batch_figure(rows);
        REQUIRE(f.panels.size() == 4);
        const plot::Panel& slab = f.panels[3];
        REQUIRE(slab.series.size() == 2);
        CHECK(slab.series[0].x == std::vector<double>{10.0, 20.0}); // no F_t where S ≥ T
        CHECK(slab.series[1].style == plot::Series::Style::Points);
        CHECK(slab.series[1].x == std::vector<double>{20.0});
        CHECK(slab.series[1].y == std::vector<double>{2000.0}); // kN
        const plot::Panel& pen = f.panels[1];
        REQUIRE(pen.series.size() == 2);
        CHECK(pen.series[1].label == "the block reaches the slab (S ≥ T, no F_t)");
        CHECK(pen.series[1].x == std::vector<double>{30.0});
        CHECK(pen.series[1].y[0] == doctest::Approx(0.9));
    }

    TEST_CASE("Monte Carlo: histogram shares summing to 100 %, exceedance on a log axis") {
        core::MonteCarloResult r;
        for (int i = 1; i <= 40; ++i) {
            core::SampleOutput o;
            o.peak_force = 1.0e5 * i;
            o.thickness = 0.9;
            if (i <= 30)
                o.peak_transmitted_force = 2.0e5 * i; // 10 samples reach the slab
            r.outputs.push_back(o);
        }
        const plot::Figure f = report::uncertainty_figure(studies::monte_carlo_distributions(r, 8),
                                                          core::Dimension::Axisymmetric3D);
        REQUIRE(f.panels.size() == 2);
        const plot::Panel& hist = f.panels[0];
        REQUIRE(hist.series.size() == 2);
        CHECK(hist.x_label == "force [kN]");
        // Each bin is two points of its share: the shares of F_f's bins sum to 100 %.
        double total = 0.0;
        for (std::size_t k = 1; k + 1 < hist.series[0].y.size(); k += 2)
            total += hist.series[0].y[k];
        CHECK(total == doctest::Approx(100.0));
        CHECK(hist.series[0].x.front() == doctest::Approx(100.0)); // 1e5 N in kN
        const plot::Panel& exceed = f.panels[1];
        CHECK(exceed.log_y);
        CHECK(exceed.series[1].label ==
              "F_t on the slab (10 samples reach the slab: above every F_t)");
        CHECK(exceed.series[1].y.back() == doctest::Approx(11.0 / 40.0));
    }

} // TEST_SUITE
