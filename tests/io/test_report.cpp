// Reports: the same numbers in every format, in the right units.
#include "rockshed/core/units.hpp"
#include "rockshed/io/case.hpp"
#include "rockshed/io/report.hpp"

#include <doctest/doctest.h>

#include <cstdio>
#include <sstream>

using namespace rockshed;
using doctest::Approx;

namespace {

io::Case paper_type2() {
    return io::read_case_file(std::string(ROCKSHED_SOURCE_DIR) + "/examples/paper_5_2_type2.toml");
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    std::stringstream in(s);
    std::string item;
    while (std::getline(in, item, sep)) out.push_back(item);
    return out;
}

// The peak as the JSON writer prints it, and in kN with one decimal as text does.
std::string fmt_peak(const core::ImpactResult& r) {
    std::ostringstream s;
    s.precision(17);
    s << r.summary.peak_force;
    return s.str();
}
std::string fmt_kn(const core::ImpactResult& r) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.1f", units::to_kN(r.summary.peak_force));
    return buf;
}

} // namespace

TEST_SUITE("io/report") {

TEST_CASE("JSON carries the required SI keys with the summary's values") {
    const io::Case c = paper_type2();
    const auto r = core::simulate_impact(c.model, c.solver);
    const std::string json = io::impact_report(c, r, io::ReportFormat::Json, "test");
    for (const char* key : {"\"peak_force_N\"", "\"time_to_peak_s\"", "\"first_wave_duration_s\"", "\"impulse_Ns\"",
                            "\"max_penetration_m\"", "\"impact_velocity_m_s\"", "\"steps\"", "\"per_metre_depth\": true"})
        CHECK(json.find(key) != std::string::npos);
    CHECK(json.find(fmt_peak(r)) != std::string::npos);
}

TEST_CASE("CSV: one header row and one data row in SI") {
    const io::Case c = paper_type2();
    const auto r = core::simulate_impact(c.model, c.solver);
    const auto lines = split(io::impact_report(c, r, io::ReportFormat::Csv, "test"), '\n');
    REQUIRE(lines.size() == 2);
    const auto head = split(lines[0], ','), row = split(lines[1], ',');
    REQUIRE(head.size() == row.size());
    for (std::size_t i = 0; i < head.size(); ++i)
        if (head[i] == "peak_force_N") CHECK(std::stod(row[i]) == Approx(r.summary.peak_force).epsilon(1e-12));
}

TEST_CASE("text and Markdown are in kN per metre and ms for a 2D case") {
    const io::Case c = paper_type2();
    const auto r = core::simulate_impact(c.model, c.solver);
    const std::string text = io::impact_report(c, r, io::ReportFormat::Text, "test");
    const std::string kn = fmt_kn(r);
    CHECK(text.find(kn + " kN/m") != std::string::npos);
    CHECK(text.find("per metre of depth") != std::string::npos);
    CHECK(text.find("first (main) wave only") != std::string::npos);
    const std::string md = io::impact_report(c, r, io::ReportFormat::Markdown, "test");
    CHECK(md.find("| peak impact force | " + kn + " | kN/m |") != std::string::npos);
}

TEST_CASE("waveform CSV columns") {
    const io::Case c = paper_type2();
    const auto r = core::simulate_impact(c.model, c.solver);
    const auto lines = split(io::waveform_csv(r), '\n');
    CHECK(lines[0] == "t_s,penetration_m,velocity_m_s,stress_Pa,contact_area_m2,projected_area_m2,contact_angle_deg,force_N");
    CHECK(lines.size() == r.waveform.size() + 1);
    const auto last = split(lines.back(), ',');
    CHECK(std::stod(last[7]) == Approx(r.waveform.back().force));
}

TEST_CASE("unknown format") { CHECK_THROWS_AS(io::parse_report_format("xml"), std::invalid_argument); }

} // TEST_SUITE
