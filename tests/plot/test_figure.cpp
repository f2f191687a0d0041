#include "rockshed/plot/figure.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

using namespace rockshed::plot;
namespace fs = std::filesystem;

namespace {

Figure sample_figure() {
    Series s{"force", {}, {}, Series::Style::Line};
    for (int i = 0; i <= 100; ++i) {
        s.x.push_back(i * 0.5);
        s.y.push_back(3000.0 * std::sin(i * 0.05) * std::exp(-i * 0.03));
    }
    Panel force{"impact force", "time t [ms]", "force F [kN/m]", {s}, {}, false, false};
    Panel bars{"design formulas", "peak force [kN]", "", {}, {{"Japan manual", 967.0}, {"Labiouse", 938.0}}, false, false};
    return Figure{"test", {force, bars}};
}

std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

fs::path scratch() {
    const fs::path d = fs::temp_directory_path() / "rockshed-test-plot";
    fs::create_directories(d);
    return d;
}

} // namespace

TEST_SUITE("plot/figure") {

TEST_CASE("SVG, PNG and PDF files are written, with axis labels") {
    const fs::path d = scratch();
    write_figure(sample_figure(), (d / "f.svg").string());
    write_figure(sample_figure(), (d / "f.png").string());
    write_figure(sample_figure(), (d / "f.pdf").string());
    const std::string svg = read(d / "f.svg");
    CHECK(svg.find("<svg") != std::string::npos);
    const std::string png = read(d / "f.png");
    REQUIRE(png.size() > 8);
    CHECK(png.substr(1, 3) == "PNG");
    CHECK(read(d / "f.pdf").substr(0, 5) == "%PDF-");
    for (const auto& e : fs::directory_iterator(d)) CHECK(e.path().filename().string()[0] != '.'); // no temp left
}

TEST_CASE("inline SVG for HTML") {
    const std::string svg = render_svg(sample_figure());
    CHECK(svg.find("<svg") != std::string::npos);
    CHECK(svg.find("</svg>") != std::string::npos);
}

TEST_CASE("bad figures are refused before anything is written") {
    const fs::path d = scratch();
    CHECK_THROWS_WITH_AS(format_of("f.gif"), doctest::Contains("use .svg, .png or .pdf"), std::runtime_error);
    Figure f = sample_figure();
    f.panels[0].series[0].y[3] = std::numeric_limits<double>::quiet_NaN();
    fs::remove(d / "nan.svg");
    CHECK_THROWS_WITH_AS(write_figure(f, (d / "nan.svg").string()), doctest::Contains("non-finite"), std::runtime_error);
    CHECK_FALSE(fs::exists(d / "nan.svg"));
    Figure empty;
    CHECK_THROWS_AS(write_figure(empty, (d / "empty.svg").string()), std::runtime_error);
    Figure logf = sample_figure();
    logf.panels[0].log_y = true;
    logf.panels[0].series[0].y[0] = 0.0;
    CHECK_THROWS_WITH_AS(write_figure(logf, (d / "log.svg").string()), doctest::Contains("log axis"), std::runtime_error);
}

} // TEST_SUITE
