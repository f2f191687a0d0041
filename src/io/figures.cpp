#include "rockshed/io/figures.hpp"

#include "rockshed/core/units.hpp"
#include "rockshed/io/report.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace rockshed::io {

plot::Figure impact_figure(const Case& c, const core::ImpactResult& r) {
    plot::Series force{"analytical model (first wave)", {}, {}, plot::Series::Style::Line};
    plot::Series pen{"penetration S", {}, {}, plot::Series::Style::Line};
    plot::Series vel{"velocity v", {}, {}, plot::Series::Style::Line};
    for (const auto& w : r.waveform) {
        const double t = units::to_ms(w.time);
        force.x.push_back(t);
        force.y.push_back(units::to_kN(w.force));
        pen.x.push_back(t);
        pen.y.push_back(w.penetration);
        vel.x.push_back(t);
        vel.y.push_back(w.velocity);
    }
    const std::string fu = force_unit(c.model.block.dimension);
    const std::string title = c.title.empty() ? c.file : c.title;
    plot::Figure f;
    f.title = title;
    f.panels.push_back({fmt::format("impact force on the block, peak {:.1f} {} at {:.2f} ms",
                                    units::to_kN(r.summary.peak_force), fu, units::to_ms(r.summary.time_to_peak)),
                        "time t [ms]", "force F [" + fu + "]", {force}, {}, false, false});
    f.panels.push_back({"penetration", "time t [ms]", "penetration S [m]", {pen}, {}, false, false});
    f.panels.push_back({"block velocity", "time t [ms]", "velocity v [m/s]", {vel}, {}, false, false});
    return f;
}

plot::Figure compare_figure(const CompareReport& report) {
    plot::Panel bars{"peak impact force on a 3D block (design formulas and, for a 3D case, the model)",
                     "peak force [kN]", "", {}, {}, false, false};
    for (const auto& row : report.rows)
        if (row.peak_force) bars.bars.push_back({row.method + " [" + row.confidence + "]", units::to_kN(*row.peak_force)});
    plot::Figure f;
    f.title = report.title;
    f.panels.push_back(bars);
    f.panel_height_px = std::max(220, 80 + 50 * static_cast<int>(bars.bars.size()));
    return f;
}

plot::Figure check_figure(const CheckResult& r) {
    plot::Series dem_force{"DEM (1 ms moving average)", {}, {}, plot::Series::Style::Line};
    plot::Series dem_pen{"DEM", {}, {}, plot::Series::Style::Line};
    for (const auto& s : r.dem.samples) {
        dem_force.x.push_back(units::to_ms(s.time));
        dem_force.y.push_back(units::to_kN(s.impact_force_avg));
        dem_pen.x.push_back(units::to_ms(s.time));
        dem_pen.y.push_back(s.penetration);
    }
    plot::Panel force{"impact force on the block: analytical model against the DEM", "time t [ms]",
                      "force F [kN/m]", {dem_force}, {}, false, false};
    plot::Panel pen{"penetration", "time t [ms]", "penetration S [m]", {dem_pen}, {}, false, false, true};
    for (const auto& run : r.runs) {
        plot::Series f{fmt::format("model, Vσ = {:.1f} m/s ({})", run.wave_speed, run.name), {}, {},
                       plot::Series::Style::Dashed};
        plot::Series p{f.label, {}, {}, plot::Series::Style::Dashed};
        for (const auto& w : run.model.waveform) {
            f.x.push_back(units::to_ms(w.time));
            f.y.push_back(units::to_kN(w.force));
            p.x.push_back(units::to_ms(w.time));
            p.y.push_back(w.penetration);
        }
        force.series.push_back(std::move(f));
        pen.series.push_back(std::move(p));
    }
    plot::Figure fig;
    fig.title = "check";
    fig.panels = {force, pen};
    return fig;
}

} // namespace rockshed::io
