// `rockshed dem pack`: the packing report from a hand-built packing.
#include "rockshed/report/dem_pack_report.hpp"

#include <doctest/doctest.h>

#include <string>

using namespace rockshed;
using report::ReportFormat;

namespace {

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

files::CachedPacking packing() {
    files::CachedPacking c;
    c.from_cache = true;
    c.path = "/cache/dem-packing-x.txt";
    c.packing.params.width = 5.0;
    c.packing.params.thickness = 0.9;
    c.packing.params.target_void_ratio = 0.23;
    auto& r = c.packing.report;
    r.discs = 5272;
    r.clumps = 1642;
    r.interior = {0.1, 4.9, 0.1, 0.8, 2.7223, 0.2342, 2147.1};
    r.box = {0.0, 5.0, 0.0, 0.9, 3.6012, 0.2496, 2120.7};
    return c;
}

std::string pack_report(ReportFormat f) {
    input::DemCase dc;
    dc.file = "cushion.toml";
    return report::render(report::dem_pack_document(packing(), dc, 0.5, 7.9e-5), f);
}

} // namespace

TEST_SUITE("report/dem_pack_report") {

    TEST_CASE("the DEM case's plausibility warnings are in every format") {
        input::DemCase dc;
        dc.file = "cushion.toml";
        dc.warnings = {"[dem.particles] density 2.65 kg/m³ is unusually small"};
        for (auto f : {ReportFormat::Text, ReportFormat::Markdown, ReportFormat::Json}) {
            const std::string out =
                report::render(report::dem_pack_document(packing(), dc, 0.5, 7.9e-5), f);
            CHECK(has(out, "[dem.particles] density 2.65 kg/m³ is unusually small"));
        }
        CHECK_FALSE(has(pack_report(ReportFormat::Json), "\"warnings\""));
    }

    TEST_CASE("text: the void ratio of the interior and of the box against the target") {
        const std::string text = pack_report(ReportFormat::Text);
        CHECK(text.rfind("DEM packing of cushion.toml (from the cache)\n", 0) == 0);
        CHECK(has(text, "void ratio interior 0.2342, box 0.2496 (target 0.23)"));
        CHECK(has(text, " 2147.1 kg/m3\n"));
        CHECK(has(text, "stable limit of the run's time step"));
    }

    TEST_CASE("JSON: the cache, the cushion, then each window as an object") {
        const std::string json = pack_report(ReportFormat::Json);
        CHECK(json.rfind("{\n  \"case\": \"cushion.toml\",\n  \"key\": ", 0) == 0);
        CHECK(has(json, "\"from_cache\": true,\n  \"cache_file\": \"/cache/dem-packing-x.txt\",\n  "
                        "\"width_m\": 5,"));
        CHECK(has(json, "\"interior\": {\n    \"x0_m\": 0.1,"));
        CHECK(has(json, "\"stable_time_step_s\": 7.9e-05"));
        CHECK(json.find("\"surface_height_m\"") < json.find("\"interior\""));
        CHECK(json.find("\"box\": {") < json.find("\"deposition_friction_coefficient\""));
        const std::string csv = pack_report(ReportFormat::Csv);
        CHECK(csv.rfind("key,value\ncase,cushion.toml\n", 0) == 0);
        CHECK_FALSE(has(csv, "x0_m")); // the windows' keys repeat: not in the key,value rows
    }

} // TEST_SUITE
