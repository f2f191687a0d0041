#include "rockshed/plot/figure.hpp"

#include <plplot.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace rockshed::plot {

namespace {

// cmap0: 0 background, 1 axes and text, 2.. series colours (colour-blind safe, Okabe & Ito 2008).
constexpr int palette[][3] = {{255, 255, 255}, {0, 0, 0},       {0, 114, 178}, {213, 94, 0},
                              {0, 158, 115},   {204, 121, 167}, {230, 159, 0}, {86, 180, 233},
                              {200, 200, 200}}; // the last one: grid lines
constexpr int palette_size = static_cast<int>(sizeof palette / sizeof palette[0]);

struct Range {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    void add(double v) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    bool empty() const { return !(lo <= hi); }
};

double axis_value(double v, bool log) {
    return log ? std::log10(v) : v;
}

void pad(Range& r, bool from_zero) {
    if (from_zero && r.lo > 0.0)
        r.lo = 0.0;
    if (r.hi == r.lo) {
        const double d = r.hi == 0.0 ? 1.0 : 0.05 * std::abs(r.hi);
        r.lo -= d;
        r.hi += d;
    } else {
        const double d = 0.04 * (r.hi - r.lo);
        if (!(from_zero && r.lo == 0.0))
            r.lo -= d;
        r.hi += d;
    }
}

void check_data(const Figure& f) {
    if (f.panels.empty())
        throw std::runtime_error("plot: the figure has no panels");
    for (const auto& p : f.panels) {
        if (p.series.empty() && p.bars.empty())
            throw std::runtime_error("plot: panel \"" + p.title + "\" has nothing to draw");
        for (const auto& s : p.series) {
            if (s.x.size() != s.y.size() || s.x.empty())
                throw std::runtime_error("plot: series \"" + s.label +
                                         "\" has mismatched or no data");
            for (std::size_t i = 0; i < s.x.size(); ++i) {
                if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]))
                    throw std::runtime_error("plot: series \"" + s.label +
                                             "\" has a non-finite value");
                if ((p.log_x && s.x[i] <= 0.0) || (p.log_y && s.y[i] <= 0.0))
                    throw std::runtime_error("plot: series \"" + s.label +
                                             "\" has a value <= 0 on a log axis");
            }
        }
        for (const auto& b : p.bars)
            if (!std::isfinite(b.value))
                throw std::runtime_error("plot: bar \"" + b.label + "\" is not finite");
    }
}

void draw_series_panel(const Panel& p) {
    Range rx, ry;
    for (const auto& s : p.series)
        for (std::size_t i = 0; i < s.x.size(); ++i) {
            rx.add(axis_value(s.x[i], p.log_x));
            ry.add(axis_value(s.y[i], p.log_y));
        }
    pad(rx, false);
    pad(ry, !p.log_y && ry.lo >= 0.0);
    plvpor(0.11, 0.97, 0.16, 0.88);
    plwind(rx.lo, rx.hi, ry.lo, ry.hi);
    plcol0(static_cast<PLINT>(palette_size - 1)); // light grid first, then the black frame
    plwidth(0.5);
    pllsty(1);
    plbox(p.log_x ? "gl" : "g", 0.0, 0, p.log_y ? "gl" : "g", 0.0, 0);
    plcol0(1);
    plwidth(1.0);
    // "f": fixed-point labels, never a "(×10⁴)" multiplier beside the axis (the callers pick
    // the units: t, kN, ms).
    plbox(p.log_x ? "bcnstl" : "bcnstf", 0.0, 0, p.log_y ? "bcnstvl" : "bcnstvf", 0.0, 0);
    pllab(p.x_label.c_str(), p.y_label.c_str(), p.title.c_str());
    for (std::size_t k = 0; k < p.series.size(); ++k) {
        const Series& s = p.series[k];
        const int colour = 2 + static_cast<int>(k % static_cast<std::size_t>(palette_size - 3));
        std::vector<PLFLT> x(s.x.size()), y(s.y.size());
        for (std::size_t i = 0; i < x.size(); ++i) {
            x[i] = axis_value(s.x[i], p.log_x);
            y[i] = axis_value(s.y[i], p.log_y);
        }
        plcol0(colour);
        plwidth(2.0);
        const auto n = static_cast<PLINT>(x.size());
        if (s.style == Series::Style::Points) {
            plpoin(n, x.data(), y.data(), 4);
        } else {
            pllsty(s.style == Series::Style::Dashed ? 2 : 1);
            plline(n, x.data(), y.data());
        }
        if (!s.label.empty()) {
            plcol0(colour);
            const double line = static_cast<double>(p.legend_bottom ? p.series.size() - 1 - k : k);
            plmtex(p.legend_bottom ? "b" : "t", -1.6 - 1.5 * line, 0.97, 1.0, s.label.c_str());
        }
    }
    pllsty(1);
    plwidth(1.0);
}

// Characters of a UTF-8 label (its bytes that do not continue a character).
double label_chars(const std::string& s) {
    return static_cast<double>(std::count_if(
        s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

void draw_bar_panel(const Panel& p) {
    constexpr double vp_left = 0.06, vp_right = 0.97;
    Range rx;
    rx.add(0.0);
    for (const auto& b : p.bars)
        rx.add(b.value);
    // Room for each label right of its bar: its width estimated from the character height
    // (a character is taken as 0.8 of it wide, more than the sans-serif fonts' mean), so
    // that no label runs past the frame, and at least 45 % of the longest bar.
    PLFLT def_ht = 0.0, ht = 0.0, sx0 = 0.0, sx1 = 0.0, sy0 = 0.0, sy1 = 0.0;
    plgchr(&def_ht, &ht);           // [mm]
    plgspa(&sx0, &sx1, &sy0, &sy1); // the subpage [mm]
    const double frame_mm = (vp_right - vp_left) * (sx1 - sx0);
    double range = 1.45 * (rx.hi - rx.lo);
    for (const auto& b : p.bars) {
        const double share = std::min(0.9, 0.01 + 0.8 * ht * label_chars(b.label) / frame_mm);
        range = std::max(range, (std::max(b.value, 0.0) - rx.lo) / (1.0 - share));
    }
    rx.hi = rx.lo + range;
    pad(rx, true);
    const double n = static_cast<double>(p.bars.size());
    plvpor(vp_left, vp_right, 0.16, 0.88);
    plwind(rx.lo, rx.hi, 0.0, n);
    plcol0(static_cast<PLINT>(palette_size - 1));
    plwidth(0.5);
    plbox("g", 0.0, 0, "", 0.0, 0);
    plcol0(1);
    plwidth(1.0);
    plbox("bcnstf", 0.0, 0, "bc", 0.0, 0);
    pllab(p.x_label.c_str(), "", p.title.c_str());
    for (std::size_t i = 0; i < p.bars.size(); ++i) {
        const double y0 = n - 1.0 - static_cast<double>(i) + 0.15, y1 = y0 + 0.7;
        const double v = p.bars[i].value;
        PLFLT xs[4] = {0.0, v, v, 0.0}, ys[4] = {y0, y0, y1, y1};
        plcol0(2 + static_cast<int>(i % static_cast<std::size_t>(palette_size - 3)));
        plfill(4, xs, ys);
        plcol0(1);
        plptex(std::max(v, 0.0) + 0.01 * (rx.hi - rx.lo), 0.5 * (y0 + y1), 1.0, 0.0, 0.0,
               p.bars[i].label.c_str());
    }
}

const char* device_of(Format f) {
    switch (f) {
    case Format::Svg:
        return "svg";
    case Format::Png:
        return "pngcairo";
    case Format::Pdf:
        return "pdfcairo";
    }
    return "svg";
}

// PLplot reports a failure by printing to stderr and calling exit() (plexit) or by
// printing and going on (plabort). Its abort messages are kept (plsError) for our one
// error line; an exit is turned into one error line, after removing the private folder
// of the render.
PLINT plplot_error_code = 0;
char plplot_error_text[1024] = {}; // PLplot copies at most 256 characters into it

std::string plplot_abort_message() {
    std::string why = plplot_error_text;
    while (!why.empty() && (why.back() == '\n' || why.back() == ' '))
        why.pop_back();
    return why;
}
std::string& render_folder() {
    static std::string folder;
    return folder;
}

int on_plplot_exit(PLCHAR_VECTOR message) {
    std::string why = message != nullptr ? message : "";
    if (why.empty())
        why = plplot_abort_message();
    std::fprintf(stderr, "rockshed: error: plot: PLplot failed: %s\n", why.c_str());
    std::fflush(stderr);
    if (!render_folder().empty()) {
        std::error_code ec;
        std::filesystem::remove_all(render_folder(), ec);
    }
    std::_Exit(1); // nothing was written: every output is committed after the render
}

/// Throws unless PLplot has the driver `device` (its drivers folder may be missing).
void require_device(const char* device) {
    plsexit(on_plplot_exit);
    plplot_error_code = 0;
    plplot_error_text[0] = '\0';
    plsError(&plplot_error_code, plplot_error_text);
    std::vector<PLCHAR_VECTOR> menu_list(128, nullptr), name_list(128, nullptr);
    PLCHAR_VECTOR* menus = menu_list.data();
    PLCHAR_VECTOR* names = name_list.data();
    int n = static_cast<int>(name_list.size());
    plgDevs(&menus, &names, &n); // n: in, the room; out, the drivers found
    for (int i = 0; i < n; ++i)
        if (names[i] != nullptr && std::strcmp(names[i], device) == 0)
            return;
    const std::string why = plplot_abort_message();
    throw std::runtime_error(std::string("plot: PLplot has no \"") + device + "\" driver" +
                             (why.empty() ? "" : " (" + why + ")") +
                             "; install plplot-driver-cairo or set PLPLOT_DRV_DIR");
}

void draw(const Figure& f, Format format, const std::string& path) {
    check_data(f);
    require_device(device_of(format));
    plsdev(device_of(format));
    plsfnam(path.c_str());
    const int height = f.panel_height_px * static_cast<int>(f.panels.size());
    const std::string geometry = std::to_string(f.width_px) + "x" + std::to_string(height);
    plsetopt("geometry", geometry.c_str());
    plscmap0n(palette_size);
    for (int i = 0; i < palette_size; ++i)
        plscol0(i, palette[i][0], palette[i][1], palette[i][2]);
    plssub(1, static_cast<PLINT>(f.panels.size()));
    plinit();
    plschr(0.0, 0.85);
    for (std::size_t i = 0; i < f.panels.size(); ++i) {
        pladv(0);
        if (f.panels[i].bars.empty())
            draw_series_panel(f.panels[i]);
        else
            draw_bar_panel(f.panels[i]);
    }
    plend();
    if (plplot_error_code != 0)
        throw std::runtime_error("plot: PLplot failed: " + plplot_abort_message());
}

/// A folder only this process can use (mkdtemp: created exclusively, mode 0700, an
/// unpredictable name), removed with its contents when the render is done.
class PrivateFolder {
  public:
    PrivateFolder() {
        std::string pattern =
            (std::filesystem::temp_directory_path() / "rockshed-plot-XXXXXX").string();
        if (::mkdtemp(pattern.data()) == nullptr)
            throw std::runtime_error(std::string("plot: cannot create a temporary folder: ") +
                                     std::strerror(errno));
        path_ = pattern;
        render_folder() = pattern;
    }
    PrivateFolder(const PrivateFolder&) = delete;
    PrivateFolder& operator=(const PrivateFolder&) = delete;
    ~PrivateFolder() {
        render_folder().clear();
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    const std::filesystem::path& path() const { return path_; }

  private:
    std::filesystem::path path_;
};

std::string read_whole(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace

Format format_of(const std::string& path) {
    const std::string ext = std::filesystem::path(path).extension().string();
    if (ext == ".svg")
        return Format::Svg;
    if (ext == ".png")
        return Format::Png;
    if (ext == ".pdf")
        return Format::Pdf;
    throw std::runtime_error("plot: cannot tell the format of \"" + path +
                             "\" (use .svg, .png or .pdf)");
}

std::string render(const Figure& figure, Format format) {
    check_data(figure);
    const PrivateFolder folder;
    const std::filesystem::path file = folder.path() / "figure";
    draw(figure, format, file.string());
    std::string bytes = read_whole(file);
    if (bytes.empty())
        throw std::runtime_error("plot: PLplot wrote nothing");
    if (format == Format::Svg && bytes.find("<svg") == std::string::npos)
        throw std::runtime_error("plot: PLplot produced no SVG");
    return bytes;
}

std::string render_svg(const Figure& figure) {
    return render(figure, Format::Svg);
}

} // namespace rockshed::plot
