// [sweep] and [uncertainty] readers, the batch (expansion, order, failed rows, slices)
// and the study reports.
#include "rockshed/core/units.hpp"
#include "rockshed/input/case_file.hpp"
#include "rockshed/input/study.hpp"
#include "rockshed/input/toml_reader.hpp"
#include "rockshed/report/study_report.hpp"
#include "temp_dir.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/stat.h>

namespace input = rockshed::input;
namespace report = rockshed::report;
namespace core = rockshed::core;
namespace studies = rockshed::studies;
using doctest::Approx;
using input::InputError;

namespace {

const std::string source_dir = ROCKSHED_SOURCE_DIR;

// The seed paper's type 2 block; lines 1-17.
const std::string base = R"([block]
mass = 2000.0
dimension = "2d"
shape = "cap"
diameter = 1.0
cap_radius = 0.8
cap_height = 0.175

[impact]
height = 40.0

[cushion]
density = 2145.0
wave_speed = 98.3
thickness = 0.9
material = "sand"

)";

// The model and its [sweep] and [uncertainty], as batch, uncertainty and report read them.
input::CaseFile read_studies(const std::string& text, const std::string& name) {
    return input::read_case_string(text, {.sweep = true, .uncertainty = true}, name);
}

input::CaseFile study(const std::string& more) {
    return read_studies(base + more, "s.toml");
}

std::string error_of(const std::string& more) {
    try {
        study(more);
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

std::string regression_case(const std::string& more) {
    return R"([block]
mass = 2000.0
dimension = "3d"
shape = "cap"
diameter = 1.0
cap_radius = 0.8
cap_height = 0.175
[impact]
height = 2.0
[cushion]
density = 1600.0
thickness = 0.9
wave_speed = { data = ")" +
           source_dir +
           R"(/data/seed_paper_table2.csv", material = "sand", predictor = "Dc", value = 89.1 }
)" + more;
}

} // namespace

TEST_SUITE("input/study_reader") {

    TEST_CASE("a case without studies reads as before") {
        const input::CaseFile s = study("");
        CHECK_FALSE(s.sweep);
        CHECK_FALSE(s.uncertainty);
        CHECK(s.model->impact_model.mass == 2000.0);
    }

    TEST_CASE("sweep: a list, a linear and a log range, and a grid") {
        auto s = study("[sweep]\nparameter = \"mass\"\nvalues = [1000, 2000.5]\n");
        REQUIRE(s.sweep);
        CHECK(s.sweep->axes.size() == 1);
        CHECK(s.sweep->axes[0].values == std::vector<double>{1000.0, 2000.5});

        s = study("[sweep]\nparameter = \"height\"\nfrom = 10.0\nto = 50.0\nsteps = 5\n");
        CHECK(s.sweep->axes[0].values == std::vector<double>{10.0, 20.0, 30.0, 40.0, 50.0});

        s = study("[sweep]\nparameter = \"wave_speed\"\nfrom = 50.0\nto = 200.0\nsteps = "
                  "3\nspacing = \"log\"\n");
        CHECK(s.sweep->axes[0].values[0] == 50.0);
        CHECK(s.sweep->axes[0].values[1] ==
              Approx(100.0).epsilon(1e-14)); // geometric mean of 50 and 200
        CHECK(s.sweep->axes[0].values[2] == 200.0);

        s = study("[sweep]\nparameter = \"mass\"\nvalues = [1000, 2000]\n[sweep.second]\nparameter "
                  "= \"cap_radius\"\n"
                  "values = [0.6, 0.7, 0.8]\n");
        CHECK(s.sweep->size() == 6);
        CHECK(s.sweep->axes[1].parameter == core::StudyParameter::CapRadius);
    }

    TEST_CASE("sweep errors name file, line, table and key") {
        CHECK(error_of("[sweep]\nparameter = \"masss\"\nvalues = [1]\n") ==
              "s.toml:19: [sweep] parameter: unknown value \"masss\"; expected one of \"mass\", "
              "\"height\", \"velocity\", "
              "\"density\", \"wave_speed\", \"thickness\", \"diameter\", \"edge_radius\", "
              "\"cap_radius\", "
              "\"cap_height\", \"apex_angle\"");
        CHECK(error_of("[sweep]\nparameter = \"mass\"\nvalues = [1000, -5]\n") ==
              "s.toml:20: [sweep] values: item 2: must be > 0 kg (got -5)");
        CHECK(error_of("[sweep]\nparameter = \"edge_radius\"\nvalues = [0.01]\n") ==
              "s.toml:19: [sweep] parameter: \"edge_radius\" is not a parameter of shape \"cap\" "
              "(it reads: diameter, "
              "cap_radius, cap_height)");
        CHECK(error_of("[sweep]\nparameter = \"mass\"\nvalues = [1000]\nfrom = 1.0\n") ==
              "s.toml:20: [sweep] values: give either values or from/to/steps, not both");
        CHECK(error_of("[sweep]\nparameter = \"mass\"\nfrom = 1.0\nto = 2.0\nsteps = 1\n") ==
              "s.toml:22: [sweep] steps: must be in [2, 100000] (got 1)");
        CHECK(error_of("[sweep]\nparameter = \"mass\"\nfrom = 1.0\nto = 1.0\nsteps = 3\n") ==
              "s.toml:21: [sweep] to: must differ from from = 1 kg");
        CHECK(error_of("[sweep]\nparameter = \"mass\"\n") ==
              "s.toml:18: [sweep]: missing: give values = [...] or from, to and steps");
        CHECK(error_of("[sweep]\nparameter = \"mass\"\nvalues = [1]\n[sweep.second]\nparameter = "
                       "\"mass\"\nvalues = [2]\n") ==
              "s.toml:22: [sweep.second] parameter: sweeps the same parameter as [sweep]");
        CHECK(error_of("[sweep]\nparameter = \"height\"\nvalues = [1]\n[sweep.second]\nparameter = "
                       "\"velocity\"\n"
                       "values = [2]\n") == "s.toml:22: [sweep.second] parameter: height and "
                                            "velocity both set v0: sweep one of them");
        CHECK(error_of("[sweep]\nparameter = \"mass\"\nvalues = [1]\nvalue = [2]\n")
                  .find("s.toml:21: [sweep] value: unknown key; did you mean \"values\"?") == 0);
    }

    TEST_CASE("uncertainty: distributions, defaults from the case, units") {
        const auto s = study(R"([uncertainty]
samples = 2000
seed = 12
[uncertainty.mass]
distribution = "normal"
std = 100.0
[uncertainty.height]
distribution = "uniform"
low = 35.0
high = 45.0
[uncertainty.wave_speed]
distribution = "lognormal"
mean = 100.0
cov = 0.1
)");
        REQUIRE(s.uncertainty);
        const auto& u = *s.uncertainty;
        CHECK(u.settings.samples == 2000);
        CHECK(u.settings.seed == 12);
        CHECK(u.solver.rtol == 1e-6); // the Monte Carlo's default tolerance
        REQUIRE(u.inputs.inputs.size() == 3);
        // Table order of the parameters (mass, height, ..., wave_speed), not file order.
        CHECK(u.inputs.inputs[0].parameter == core::StudyParameter::Mass);
        CHECK(u.inputs.inputs[0].distribution.mean() == 2000.0); // the case's mass
        CHECK(u.inputs.inputs[0].distribution.stddev() == 100.0);
        CHECK(u.inputs.inputs[1].distribution.kind == core::DistributionKind::Uniform);
        CHECK(u.inputs.inputs[2].distribution.mean() == Approx(100.0).epsilon(1e-14));
        CHECK(u.inputs.inputs[2].distribution.stddev() == Approx(10.0).epsilon(1e-14));
        CHECK(u.described[0].distribution ==
              "normal(mean 2000, std 100) kg (mean: the case's value)");
    }

    TEST_CASE("uncertainty: slab_models chooses the slab models every sample runs") {
        const std::string mc = "[uncertainty]\nsamples = 2000\n";
        const std::string mass = "[uncertainty.mass]\ndistribution = \"normal\"\nstd = 100.0\n";
        const auto both = study(mc + mass);
        REQUIRE(both.uncertainty);
        CHECK(both.uncertainty->slab_models == input::MonteCarloSlabModels::Both);
        CHECK(both.uncertainty->settings.transmitted_force);
        CHECK(both.uncertainty->settings.finite_cushion);
        const auto finite = study(mc + "slab_models = \"finite_cushion\"\n" + mass);
        CHECK(finite.uncertainty->slab_models == input::MonteCarloSlabModels::FiniteCushion);
        CHECK_FALSE(finite.uncertainty->settings.transmitted_force);
        CHECK(finite.uncertainty->settings.finite_cushion);
        const auto transmitted = study(mc + "slab_models = \"transmitted_force\"\n" + mass);
        CHECK(transmitted.uncertainty->settings.transmitted_force);
        CHECK_FALSE(transmitted.uncertainty->settings.finite_cushion);
        for (const auto& e : input::monte_carlo_slab_models_table())
            CHECK(input::keyword(e.value) == e.keyword);
        // A typo names the file, the line, the key and the valid choices.
        const std::string e = error_of(mc + "slab_models = \"finite\"\n" + mass);
        CHECK(e.find("s.toml:20") != std::string::npos);
        CHECK(e.find("slab_models") != std::string::npos);
        CHECK(e.find("\"both\", \"finite_cushion\", \"transmitted_force\"") != std::string::npos);
    }

    TEST_CASE("uncertainty: the cone's apex angle is given in degrees and sampled in radians") {
        const std::string cone = R"([block]
mass = 2000.0
dimension = "3d"
shape = "cone"
diameter = 1.0
apex_angle = 90.0
[impact]
velocity = 10.0
[cushion]
density = 1600.0
wave_speed = 150.0
thickness = 0.9
[uncertainty]
samples = 1000
[uncertainty.apex_angle]
distribution = "normal"
std = 5.0
)";
        const auto s = read_studies(cone, "cone.toml");
        const auto& d = s.uncertainty->inputs.inputs[0].distribution;
        CHECK(d.mean() == Approx(rockshed::units::deg_to_rad(90.0)).epsilon(1e-14));
        CHECK(d.stddev() == Approx(rockshed::units::deg_to_rad(5.0)).epsilon(1e-14));
        CHECK(*s.uncertainty->described[0].mean == Approx(90.0).epsilon(1e-14));
    }

    TEST_CASE("uncertainty: a density derived Dc follows the drawn density, truncated at ρ_max") {
        // ρ = 1600 kg/m³ over ρ_max = 1800 kg/m³: Dc = 88.9 % from the densities.
        const std::string dc_case =
            R"([block]
mass = 2000.0
dimension = "3d"
shape = "hemisphere"
diameter = 1.0
[impact]
height = 20.0
[cushion]
density = 1600.0
max_dry_density = 1800.0
thickness = 0.9
wave_speed = { data = ")" +
            source_dir +
            R"(/data/seed_paper_table2.csv", material = "sand", predictor = "Dc" }
[uncertainty]
samples = 1000
[uncertainty.density]
distribution = "normal"
std = 20.0
[uncertainty.wave_speed]
distribution = "regression"
)";
        const auto s = read_studies(dc_case, "dc.toml");
        const auto& u = s.uncertainty->inputs;
        REQUIRE(u.wave_speed_regression->from_density.has_value());
        CHECK(u.wave_speed_regression->from_density->at(1600.0) == Approx(100.0 * 1600.0 / 1800.0));
        REQUIRE(u.density_limit.has_value());
        CHECK(*u.density_limit == 1800.0);
        // The predictor cannot be uncertain as well: it follows the density.
        try {
            (void)read_studies(
                dc_case +
                    "[uncertainty.wave_speed.predictor]\ndistribution = \"normal\"\nstd = 1.0\n",
                "dc.toml");
            FAIL("read");
        } catch (const InputError& e) {
            CHECK(std::string(e.what()).find("Dc follows the uncertain [uncertainty.density]") !=
                  std::string::npos);
        }
    }

    TEST_CASE("uncertainty: correlated inputs, validated where read") {
        const std::string mc = "[uncertainty]\nsamples = 1000\n[uncertainty.mass]\ndistribution = "
                               "\"normal\"\nstd = 100.0\n[uncertainty.height]\ndistribution = "
                               "\"normal\"\nstd = 2.0\n[uncertainty.correlation]\n";
        const auto s =
            study(mc + "variables = \"height, mass\"\nmatrix = [[1.0, 0.5], [0.5, 1.0]]\n");
        REQUIRE(s.uncertainty->inputs.correlation.has_value());
        const auto& r = *s.uncertainty->inputs.correlation;
        CHECK(r.variables == std::vector<core::StudyParameter>{core::StudyParameter::Height,
                                                               core::StudyParameter::Mass});
        CHECK(r.matrix == std::vector<double>{1.0, 0.5, 0.5, 1.0});
        CHECK(error_of(mc + "variables = \"height, mass\"\nmatrix = [[1.0, 0.5], [0.4, 1.0]]\n")
                  .find("[uncertainty.correlation] correlation: entry (1, 2) = 0.5 differs from "
                        "entry (2, 1)") != std::string::npos);
        CHECK(
            error_of(mc + "variables = \"height, thickness\"\nmatrix = [[1.0, 0.5], [0.5, 1.0]]\n")
                .find("[uncertainty.correlation] variables: \"thickness\" is not an uncertain "
                      "input") != std::string::npos);
        CHECK(error_of(mc + "variables = \"height, mas\"\nmatrix = [[1.0, 0.5], [0.5, 1.0]]\n")
                  .find("\"mas\" is not a study parameter") != std::string::npos);
        CHECK(
            error_of(mc +
                     "variables = \"height, mass\"\nmatrix = [[1.0, 0.5, 0.0], [0.5, 1.0, 0.0]]\n")
                .find("[uncertainty.correlation] matrix") != std::string::npos);
    }

    TEST_CASE("uncertainty errors name file, line, table and key") {
        CHECK(error_of("[uncertainty]\nsamples = 10\n[uncertainty.mass]\ndistribution = "
                       "\"normal\"\nstd = 1.0\n") ==
              "s.toml:19: [uncertainty] samples: must be in [1000, 1e+07] (got 10)");
        CHECK(error_of("[uncertainty]\nsamples = 1000\n") ==
              "s.toml:18: [uncertainty]: no uncertain input: add a table [uncertainty.NAME] for "
              "one of mass, height, "
              "velocity, density, wave_speed, thickness, diameter, edge_radius, cap_radius, "
              "cap_height, apex_angle");
        CHECK(
            error_of(
                "[uncertainty]\nsamples = 1000\n[uncertainty.mass]\ndistribution = \"gauss\"\n") ==
            "s.toml:21: [uncertainty.mass] distribution: unknown value \"gauss\"; expected one of "
            "\"normal\", "
            "\"lognormal\", \"uniform\"");
        CHECK(
            error_of(
                "[uncertainty]\nsamples = 1000\n[uncertainty.mass]\ndistribution = \"normal\"\n") ==
            "s.toml:20: [uncertainty.mass] std: give either std (in kg) or cov (std/mean), one of "
            "them");
        CHECK(error_of("[uncertainty]\nsamples = 1000\n[uncertainty.mass]\ndistribution = "
                       "\"uniform\"\nlow = 3000\n"
                       "high = 1000\n") ==
              "s.toml:23: [uncertainty.mass] high: must be > low = 3000 kg");
        CHECK(
            error_of("[uncertainty]\nsamples = 1000\n[uncertainty.velocity]\ndistribution = "
                     "\"normal\"\nstd = 1\n"
                     "[uncertainty.height]\ndistribution = \"normal\"\nstd = 1\n") ==
            "s.toml:20: [uncertainty] velocity: height and velocity both set v0: give one of them");
        CHECK(error_of("[uncertainty]\nsamples = 1000\n[uncertainty.wave_speed]\ndistribution = "
                       "\"regression\"\n") ==
              "s.toml:21: [uncertainty.wave_speed] distribution: \"regression\" needs [cushion] "
              "wave_speed given as a "
              "regression table (data, material, predictor, value)");
        CHECK(error_of("[uncertainty]\nsamples = 1000\n[uncertainty.edge_radius]\ndistribution = "
                       "\"normal\"\nstd = 1\n") ==
              "s.toml:20: [uncertainty] edge_radius: \"edge_radius\" is not a parameter of shape "
              "\"cap\" (it reads: "
              "diameter, cap_radius, cap_height)");
        CHECK(
            error_of("[uncertainty]\nsamples = 1000\n[uncertainty.mass]\ndistribution = "
                     "\"normal\"\nstd = 1\nmaen = 2\n")
                .find("s.toml:23: [uncertainty.mass] maen: unknown key; did you mean \"mean\"?") ==
            0);
        CHECK(error_of("[uncertainty]\nsamples = 1000\n[uncertainty.mas]\ndistribution = "
                       "\"normal\"\nstd = 1\n")
                  .find("s.toml:20: [uncertainty.mas]: unknown table; did you mean "
                        "[uncertainty.mass]?") == 0);
    }

    TEST_CASE("keys that the distribution or the axis does not read are errors that say why") {
        CHECK(error_of("[uncertainty]\nsamples = 1000\n[uncertainty.mass]\ndistribution = "
                       "\"normal\"\nstd = 1\nlow = 2\n") ==
              "s.toml:23: [uncertainty.mass] low: does not apply with distribution = \"normal\" "
              "(read "
              "here: distribution, mean, std)");
        CHECK(error_of("[uncertainty]\nsamples = 1000\n[uncertainty.wave_speed]\ndistribution = "
                       "\"uniform\"\nlow = 50\nhigh = 150\nscatter = \"none\"\n") ==
              "s.toml:24: [uncertainty.wave_speed] scatter: does not apply with distribution = "
              "\"uniform\" (read here: distribution, high, low)");
        CHECK(error_of("[uncertainty]\nsamples = 1000\n[uncertainty.wave_speed]\ndistribution = "
                       "\"normal\"\nstd = 5\n[uncertainty.wave_speed.predictor]\ndistribution = "
                       "\"normal\"\nstd = 1\n") ==
              "s.toml:23: [uncertainty.wave_speed.predictor]: does not apply with distribution = "
              "\"normal\" (read here: distribution, mean, std)");
        CHECK(
            error_of("[sweep]\nparameter = \"mass\"\nvalues = [1000]\nspacing = \"log\"\n") ==
            "s.toml:21: [sweep] spacing: does not apply with values = [...] (read here: parameter, "
            "values)");
    }

    TEST_CASE("a misplaced study key names the table it belongs to") {
        CHECK(error_of("[uncertainty]\nsamples = 1000\ndistribution = \"normal\"\n") ==
              "s.toml:20: [uncertainty] distribution: unknown key; it is a key of "
              "[uncertainty.mass], "
              "[uncertainty.height], [uncertainty.velocity], [uncertainty.density], "
              "[uncertainty.wave_speed], [uncertainty.wave_speed.predictor], "
              "[uncertainty.thickness], "
              "[uncertainty.diameter], [uncertainty.edge_radius], [uncertainty.cap_radius], "
              "[uncertainty.cap_height], [uncertainty.apex_angle] (known keys here: samples, seed, "
              "confidence, rtol, slab_models)");
        CHECK(error_of("[sweep]\nparameter = \"mass\"\nvalues = [1000]\nsamples = 1000\n")
                  .find("s.toml:21: [sweep] samples: unknown key; it is a key of [uncertainty]") ==
              0);
    }

    TEST_CASE("uncertainty: the wave speed from the case's regression, with an uncertain Dc") {
        const auto s = read_studies(regression_case(R"([uncertainty]
samples = 1000
[uncertainty.wave_speed]
distribution = "regression"
scatter = "normal"
[uncertainty.wave_speed.predictor]
distribution = "normal"
std = 1.0
)"),
                                    "r.toml");
        const auto& u = *s.uncertainty;
        REQUIRE(u.inputs.wave_speed_regression);
        const auto& reg = *u.inputs.wave_speed_regression;
        CHECK(reg.scatter == core::WaveSpeedRegressionInput::Scatter::Normal);
        CHECK(reg.predictor == 89.1);
        CHECK(reg.fit.at(89.1) ==
              Approx(s.model->wave_speed.value).epsilon(1e-12)); // the case reader's own fit
        REQUIRE(reg.predictor_distribution);
        CHECK(reg.predictor_distribution->mean() == 89.1);
        CHECK(u.inputs.inputs.empty());
        CHECK(reg.predictor_name == "Dc");
        CHECK_FALSE(reg.allow_extrapolation); // as the case's [cushion] wave_speed
        CHECK(u.inputs.wave_speed_floor == 0.0);
    }

    TEST_CASE("uncertainty: a floor for Vσ in m/s, with any distribution of wave_speed") {
        const auto s = read_studies(regression_case(R"([uncertainty]
samples = 1000
[uncertainty.wave_speed]
distribution = "regression"
floor = 80.0
)"),
                                    "r.toml");
        CHECK(s.uncertainty->inputs.wave_speed_floor == 80.0);
        CHECK_THROWS_WITH_AS(read_studies(regression_case(R"([uncertainty]
samples = 1000
[uncertainty.wave_speed]
distribution = "regression"
floor = -1.0
)"),
                                          "r.toml"),
                             doctest::Contains("[uncertainty.wave_speed] floor: must be >= 0"),
                             input::InputError);
    }

    TEST_CASE("batch: rows in input order, a failing case in its own row, sweeps expanded") {
        const std::string ex = source_dir + "/examples/";
        auto rows = studies::plan_batch(input::read_batch_cases(
            {ex + "batch", ex + "no_such_case.toml", ex + "sweep_type2_mass_height.toml"}));
        REQUIRE(rows.size() == 4 + 1 + 15);
        CHECK(rows[0].source->name == ex + "batch/a_type1_flat.toml"); // directory: sorted by name
        CHECK(rows[3].source->name == ex + "batch/d_fails_unstable_paper_scheme.toml");
        CHECK(rows[4].error == ex + "no_such_case.toml: file: no such case file");
        CHECK(rows[5].varied.size() == 2);
        CHECK(input::describe_point(rows[5].varied) == "mass = 1000 kg, height = 10 m");
        CHECK(input::describe_point(rows[6].varied) ==
              "mass = 1000 kg, height = 20 m"); // the second axis innermost
        for (std::size_t i = 0; i < rows.size(); ++i)
            CHECK(rows[i].index == i + 1);

        auto serial = rows;
        studies::run_batch(serial, 1);
        studies::run_batch(rows, 3);
        for (std::size_t i = 0; i < rows.size(); ++i) {
            CAPTURE(i);
            CHECK(rows[i].ok() == serial[i].ok());
            CHECK(rows[i].error == serial[i].error);
            if (rows[i].ok())
                CHECK(rows[i].summary->peak_force == serial[i].summary->peak_force);
        }
        CHECK(rows[0].ok());
        CHECK_FALSE(rows[3].ok());
        CHECK(rows[3].error.find("the paper scheme is unstable for this case") == 0);
        CHECK_FALSE(rows[4].ok());
        // The sweep point with the case's own values equals the case run alone.
        auto alone = studies::plan_batch(input::read_batch_cases({ex + "paper_5_2_type2.toml"}));
        studies::run_batch(alone, 1);
        const auto& point = rows[5 + 5 + 3]; // mass 2000 kg (second value), height 40 m (fourth)
        CHECK(input::describe_point(point.varied) == "mass = 2000 kg, height = 40 m");
        CHECK(point.summary->peak_force == Approx(alone[0].summary->peak_force).epsilon(1e-12));

        const std::string csv = report::batch_report(rows, report::ReportFormat::Csv, "test");
        CHECK(csv.find("nan") == std::string::npos);
        CHECK(csv.find("inf") == std::string::npos);
        CHECK(csv.rfind("row,case,dimension,sweep_1_parameter,sweep_1_value,sweep_1_unit,", 0) ==
              0);
        CHECK(
            csv.find("\n5," + ex +
                     "no_such_case.toml,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,error,") !=
            std::string::npos);
        const std::string json = report::batch_report(rows, report::ReportFormat::Json, "test");
        CHECK(json.find("\"rows_failed\": 2") != std::string::npos);
    }

    TEST_CASE("batch DIR: every entry it does not run is a failed row saying why") {
        namespace fs = std::filesystem;
        const fs::path d = rockshed::test::unique_temp_dir("batch-skips");
        fs::create_directories(d / "e_folder");
        fs::copy_file(source_dir + "/examples/paper_5_2_type1.toml", d / "a.toml");
        std::ofstream(d / "b_notes.txt") << "not a case\n";
        fs::create_symlink(d / "missing.toml", d / "c_dangling.toml");
        REQUIRE(::mkfifo((d / "d_pipe.toml").c_str(), 0600) == 0);
        auto rows = studies::plan_batch(input::read_batch_cases({d.string()}));
        REQUIRE(rows.size() == 5);
        CHECK(rows[0].source->name == (d / "a.toml").string());
        CHECK(rows[0].readable());
        const std::string dir = d.string() + "/";
        CHECK(rows[1].error == dir + "b_notes.txt: skipped: not a case file (*.toml)");
        CHECK(rows[2].error == dir + "c_dangling.toml: skipped: a dangling symbolic link");
        CHECK(rows[3].error == dir + "d_pipe.toml: skipped: not a regular file (a FIFO)");
        CHECK(rows[4].error ==
              dir + "e_folder: skipped: a folder (batch does not search sub-folders)");
        for (std::size_t i = 1; i < rows.size(); ++i)
            CHECK_FALSE(rows[i].ok());
        studies::run_batch(rows, 1);
        const std::string text = report::batch_report(rows, report::ReportFormat::Text, "test");
        CHECK(text.find("rockshed batch: 5 inputs found, 1 run, 4 failed; 5 rows, 4 failed") !=
              std::string::npos);
        fs::remove_all(d);
    }

    TEST_CASE("a directory without case files, or one that cannot be listed, is an error") {
        CHECK_THROWS_WITH_AS(input::read_batch_cases({source_dir + "/data"}),
                             doctest::Contains("no *.toml case files in the directory"),
                             std::runtime_error);
    }

    TEST_CASE("the Monte Carlo report renders every format, without NaN") {
        auto s = study("[uncertainty]\nsamples = 1000\nseed = 3\n[uncertainty.mass]\ndistribution "
                       "= \"normal\"\nstd = 100\n");
        const auto& u = *s.uncertainty;
        const auto r = core::run_monte_carlo(s.model->impact_model, s.model->shape, u.solver,
                                             u.inputs, u.settings);
        for (auto f : {report::ReportFormat::Text, report::ReportFormat::Markdown,
                       report::ReportFormat::Csv, report::ReportFormat::Json}) {
            const std::string out = report::uncertainty_report(s, r, f, "test");
            CHECK(out.find("nan") == std::string::npos);
        }
        const std::string csv = report::uncertainty_report(s, r, report::ReportFormat::Csv, "test");
        CHECK(csv.rfind("quantity,samples,mean,mean_standard_error,std,std_standard_error,min,max,"
                        "kurtosis,heavy_tailed,q5,q5_low,q5_high,q50,",
                        0) == 0);
        CHECK(csv.find("\npeak_force_N,1000,") != std::string::npos);
        const std::string text =
            report::uncertainty_report(s, r, report::ReportFormat::Text, "test");
        CHECK(text.find("1000 samples, seed 3, adaptive rtol = 1e-06") != std::string::npos);
    }

    TEST_CASE("the Monte Carlo report says which slab models ran") {
        auto s =
            study("[uncertainty]\nsamples = 1000\nseed = 3\nslab_models = "
                  "\"finite_cushion\"\n[uncertainty.mass]\ndistribution = \"normal\"\nstd = 100\n");
        const auto& u = *s.uncertainty;
        const auto r = core::run_monte_carlo(s.model->impact_model, s.model->shape, u.solver,
                                             u.inputs, u.settings);
        CHECK_FALSE(r.peak_transmitted_force); // the transmitted-force model did not run
        const std::string text =
            report::uncertainty_report(s, r, report::ReportFormat::Text, "test");
        CHECK(text.find("(order statistics); the load on the slab by the finite cushion only") !=
              std::string::npos);
        const std::string json =
            report::uncertainty_report(s, r, report::ReportFormat::Json, "test");
        CHECK(json.find("\"slab_models\": \"finite_cushion\"") != std::string::npos);
        CHECK(json.find("peak_force_finite_cushion_N") != std::string::npos);
    }

} // TEST_SUITE

TEST_SUITE("input/study_reader units") {
    TEST_CASE("sweep values and distribution parameters may carry units of the parameter") {
        const input::CaseFile s =
            study("[sweep]\nparameter = \"mass\"\nvalues = [\"1.5 t\", 2500.0]\n"
                  "[uncertainty]\nsamples = 1000\n[uncertainty.mass]\n"
                  "distribution = \"normal\"\nmean = \"2 t\"\nstd = \"100 kg\"\n");
        REQUIRE(s.sweep);
        REQUIRE(s.sweep->axes.size() == 1);
        CHECK(s.sweep->axes[0].values == std::vector<double>{1500.0, 2500.0});
        REQUIRE(s.uncertainty);
        REQUIRE(s.uncertainty->described.size() == 1);
        CHECK(s.uncertainty->described[0].mean.value() == Approx(2000.0));
        CHECK(s.uncertainty->described[0].stddev.value() == Approx(100.0));
        CHECK(error_of("[sweep]\nparameter = \"mass\"\nfrom = \"1 m\"\nto = 2000\nsteps = 3\n") ==
              "s.toml:20: [sweep] from: \"1 m\": m is not a unit of mass (accepted: kg, t, g); m "
              "is a unit of length");
    }
}
