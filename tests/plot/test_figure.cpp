#include "rockshed/plot/figure.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>

#include <stdlib.h>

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
    Panel bars{"design formulas",
               "peak force [kN]",
               "",
               {},
               {{"Japan manual", 967.0}, {"Labiouse", 938.0}},
               false,
               false};
    return Figure{"test", {force, bars}};
}

/// The private temporary folders of render() in the temporary directory.
int plot_folders() {
    int n = 0;
    for (const auto& e : fs::directory_iterator(fs::temp_directory_path()))
        n += e.path().filename().string().rfind("rockshed-plot-", 0) == 0;
    return n;
}

/// TMPDIR set to a folder of this test's own while it lives (other tests that render at
/// the same time, in other processes, keep their temporaries out of the count).
class PrivateTemporaryDirectory {
  public:
    PrivateTemporaryDirectory() {
        std::string pattern = (fs::temp_directory_path() / "rockshed-test-tmp-XXXXXX").string();
        REQUIRE(::mkdtemp(pattern.data()) != nullptr);
        path_ = pattern;
        if (const char* old = std::getenv("TMPDIR"))
            old_ = old;
        ::setenv("TMPDIR", path_.c_str(), 1);
    }
    ~PrivateTemporaryDirectory() {
        if (old_)
            ::setenv("TMPDIR", old_->c_str(), 1);
        else
            ::unsetenv("TMPDIR");
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    PrivateTemporaryDirectory(const PrivateTemporaryDirectory&) = delete;
    PrivateTemporaryDirectory& operator=(const PrivateTemporaryDirectory&) = delete;

  private:
    std::string path_;
    std::optional<std::string> old_;
};

} // namespace

TEST_SUITE("plot/figure") {

    TEST_CASE("SVG, PNG and PDF are rendered to bytes, no temporary is left") {
        const PrivateTemporaryDirectory private_tmp;
        REQUIRE(plot_folders() == 0);
        const int before = plot_folders();
        const std::string svg = render(sample_figure(), Format::Svg);
        CHECK(svg.find("<svg") != std::string::npos);
        // 900 px wide, two panels of 330 px (the Figure defaults)
        CHECK(svg.find("viewBox=\"0 0 900 660\"") != std::string::npos);
        const std::string png = render(sample_figure(), Format::Png);
        REQUIRE(png.size() > 8);
        CHECK(png.substr(1, 3) == "PNG");
        CHECK(render(sample_figure(), Format::Pdf).substr(0, 5) == "%PDF-");
        CHECK(plot_folders() == before);
    }

    TEST_CASE("inline SVG for HTML") {
        const std::string svg = render_svg(sample_figure());
        CHECK(svg.find("<svg") != std::string::npos);
        CHECK(svg.find("</svg>") != std::string::npos);
    }

    TEST_CASE("the format is the file's extension") {
        CHECK(format_of("a/b.svg") == Format::Svg);
        CHECK(format_of("b.png") == Format::Png);
        CHECK(format_of("b.pdf") == Format::Pdf);
        CHECK_THROWS_WITH_AS(format_of("f.gif"), doctest::Contains("use .svg, .png or .pdf"),
                             std::runtime_error);
    }

    TEST_CASE("bad figures are refused") {
        Figure f = sample_figure();
        f.panels[0].series[0].y[3] = std::numeric_limits<double>::quiet_NaN();
        CHECK_THROWS_WITH_AS(render(f, Format::Svg), doctest::Contains("non-finite"),
                             std::runtime_error);
        Figure empty;
        CHECK_THROWS_AS(render(empty, Format::Png), std::runtime_error);
        Figure logf = sample_figure();
        logf.panels[0].log_y = true;
        logf.panels[0].series[0].y[0] = 0.0;
        CHECK_THROWS_WITH_AS(render(logf, Format::Svg), doctest::Contains("log axis"),
                             std::runtime_error);
    }

} // TEST_SUITE
