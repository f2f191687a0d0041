#pragma once
// Figures for reports, drawn with PLplot (Debian's libplplot-dev, cairo driver for PNG
// and PDF, PLplot's own SVG driver). A figure is a stack of panels; each panel has
// line series or horizontal bars, axis labels with units, and a legend. The caller
// converts to the units it wants on the axes (ms, kN): this module only draws.
#include <string>
#include <vector>

namespace rockshed::plot {

struct Series {
    enum class Style { Line, Dashed, Points };
    std::string label;
    std::vector<double> x, y;
    Style style = Style::Line;
};

struct Bar {
    std::string label;
    double value = 0.0;
};

struct Panel {
    std::string title;
    std::string x_label; ///< with its unit, e.g. "time t [ms]"
    std::string y_label; ///< with its unit, e.g. "force F [kN/m]"
    std::vector<Series> series;
    std::vector<Bar> bars; ///< horizontal bars instead of series (x_label is the value axis)
    bool log_x = false;
    bool log_y = false;
    bool legend_bottom = false; ///< legend at the lower right instead of the upper right
};

struct Figure {
    std::string title;
    std::vector<Panel> panels;
    int width_px = 900;        ///< [px]
    int panel_height_px = 330; ///< [px] per panel
};

enum class Format { Svg, Png, Pdf };

/// The format named by the file's extension (.svg, .png, .pdf); throws otherwise.
Format format_of(const std::string& path);

/// The figure as the bytes of a document in `format`. This module writes no file the
/// user sees: PLplot draws into a private temporary folder (created exclusively, mode
/// 0700, an unpredictable name), the document is read back and the folder removed; the
/// caller writes the bytes (files/output_file.hpp). Throws std::runtime_error for an empty
/// figure, non-finite data, or a driver that wrote nothing.
std::string render(const Figure& figure, Format format);

/// The figure as an SVG document (for inline use in HTML): render(figure, Format::Svg).
std::string render_svg(const Figure& figure);

} // namespace rockshed::plot
