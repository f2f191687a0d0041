#include "rockshed/report/figures.hpp"

#include "rockshed/core/study_parameters.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/report/dem_run_report.hpp"
#include "rockshed/report/number_format.hpp"
#include "rockshed/report/report.hpp"
#include "rockshed/report/study_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace rockshed::report {

plot::Figure impact_figure(const input::Case& c, const core::ImpactResult& r,
                           const std::optional<core::TransmissionResult>& slab) {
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
    const std::string fu = force_unit(c.impact_model.block.dimension);
    const std::string title = c.title.empty() ? c.file : c.title;
    plot::Figure f;
    f.title = title;
    f.panels.push_back(
        {fmt::format("impact force on the block, peak {} {} at {} ms",
                     format_number(units::to_kN(r.summary.peak_force), 1, "peak force"), fu,
                     format_number(units::to_ms(r.summary.time_to_peak), 2, "time to peak")),
         "time t [ms]",
         "force F [" + fu + "]",
         {force},
         {},
         false,
         false});
    if (slab && slab->valid && !slab->waveform.empty()) {
        plot::Series with_return{
            "block, with the returning wave", {}, {}, plot::Series::Style::Dashed};
        plot::Series on_slab{"transmitted to the slab F_t", {}, {}, plot::Series::Style::Line};
        for (const auto& w : slab->waveform) {
            with_return.x.push_back(units::to_ms(w.time));
            with_return.y.push_back(units::to_kN(w.block_force));
            on_slab.x.push_back(units::to_ms(w.time));
            on_slab.y.push_back(units::to_kN(w.transmitted_force));
        }
        plot::Panel& p = f.panels.back();
        p.title =
            fmt::format("force on the block (peak {} {}) and on the slab (peak {} {} at {} ms)",
                        format_number(units::to_kN(r.summary.peak_force), 1, "peak force"), fu,
                        format_number(units::to_kN(slab->peak_transmitted_force), 1, "F_t"), fu,
                        format_number(units::to_ms(slab->time_to_peak_transmitted), 2, "t"));
        p.series.push_back(with_return);
        p.series.push_back(on_slab);
    }
    f.panels.push_back(
        {"penetration", "time t [ms]", "penetration S [m]", {pen}, {}, false, false});
    f.panels.push_back(
        {"block velocity", "time t [ms]", "velocity v [m/s]", {vel}, {}, false, false});
    if (slab && slab->valid) {
        const core::Dimension dim = c.impact_model.block.dimension;
        const bool plane = dim == core::Dimension::Plane2D;
        plot::Series p{"at the peak of F_t", {}, {}, plot::Series::Style::Line};
        const double reach = slab->spread.footprint_half_width + 3.0 * slab->spread.spread_sd;
        for (int i = -100; i <= 100; ++i) {
            const double x = reach * i / 100.0;
            p.x.push_back(x);
            p.y.push_back(units::to_kPa(
                core::slab_pressure(slab->spread, slab->peak_transmitted_force, x, dim)));
        }
        f.panels.push_back(
            {fmt::format("pressure on the slab ({} holding 90 %: {} m)",
                         plane ? "half-width" : "radius",
                         format_number(slab->spread.half_width_90, 2, "a90")),
             plane ? "distance from the impact point x [m]" : "distance from the axis r [m]",
             plane ? "line pressure [kPa] (kN/m per m)" : "pressure [kPa]",
             {p},
             {},
             false,
             false});
    }
    return f;
}

plot::Figure compare_figure(const CompareReport& report) {
    plot::Panel bars{
        "peak impact force on a 3D block (design formulas and, for a 3D case, the model)",
        "peak force [kN]",
        "",
        {},
        {},
        false,
        false};
    plot::Panel slab{"load on the slab (3D case: the transmitted-force model)",
                     "peak force [kN]",
                     "",
                     {},
                     {},
                     false,
                     false};
    for (const auto& row : report.rows) {
        if (!row.peak_force)
            continue;
        if (row.gives == core::LoadTarget::Block)
            bars.bars.push_back(
                {row.method + " [" + std::string(method_confidence_label(row.confidence)) + "]",
                 units::to_kN(*row.peak_force)});
        else
            slab.bars.push_back({row.keyword == "model-finite-slab"
                                     ? "F_t, finite cushion"
                                     : "F_t, transmitted-force model",
                                 units::to_kN(*row.peak_force)});
    }
    plot::Figure f;
    f.title = report.title;
    f.panels.push_back(bars);
    if (!slab.bars.empty() && !bars.bars.empty())
        f.panels.push_back(slab);
    f.panel_height_px = std::max(220, 80 + 50 * static_cast<int>(bars.bars.size()));
    return f;
}

plot::Figure check_figure(const input::DemRunCase& c, const studies::CheckResult& r) {
    const std::string seeds = std::to_string(r.calibration.seeds.size());
    plot::Series dem_force{"DEM, mean of " + seeds + " seeds (" + dem_smoothing(c.scene) + ")",
                           {},
                           {},
                           plot::Series::Style::Line};
    plot::Series dem_pen{"DEM, mean of " + seeds + " seeds", {}, {}, plot::Series::Style::Line};
    for (const auto& s : r.dem().samples) {
        dem_force.x.push_back(units::to_ms(s.time));
        dem_force.y.push_back(units::to_kN(s.impact_force_avg));
        dem_pen.x.push_back(units::to_ms(s.time));
        dem_pen.y.push_back(s.penetration);
    }
    plot::Panel force{"impact force on the block: analytical model against the DEM",
                      "time t [ms]",
                      "force F [kN/m]",
                      {dem_force},
                      {},
                      false,
                      false};
    plot::Panel pen{"penetration", "time t [ms]", "penetration S [m]", {dem_pen}, {}, false,
                    false,         true};
    for (const auto& run : r.runs) {
        plot::Series f{fmt::format("model, Vσ = {} m/s ({})",
                                   format_number(run.wave_speed, 1, "Vσ"),
                                   studies::check_run_name(run.kind)),
                       {},
                       {},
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

namespace {

// A batch whose rows are not one sweep: a bar per row.
plot::Figure batch_bars_figure(const std::vector<const studies::BatchRow*>& ok) {
    plot::Figure f;
    f.title = "batch";
    plot::Panel bars{"peak impact force of each case (2D cases per metre)",
                     "peak force [kN or kN/m]",
                     "",
                     {},
                     {},
                     false,
                     false};
    for (const studies::BatchRow* r : ok)
        bars.bars.push_back({fmt::format("{}: {}", r->index,
                                         std::filesystem::path(r->source->name).stem().string()),
                             units::to_kN(r->summary->peak_force)});
    f.panels.push_back(bars);
    f.panel_height_px = std::max(220, 80 + 40 * static_cast<int>(bars.bars.size()));
    return f;
}

// The rows of a sweep as curves: one per value of the second input (or one without it).
std::vector<std::pair<std::string, std::vector<const studies::BatchRow*>>>
batch_curves(const std::vector<const studies::BatchRow*>& ok) {
    std::vector<std::pair<std::string, std::vector<const studies::BatchRow*>>> curves;
    for (const studies::BatchRow* r : ok) {
        std::string key;
        if (r->varied.size() > 1) {
            const auto& e = core::study_parameter_entry(r->varied[1].parameter);
            const StudyDisplay second = study_display(r->varied[1].parameter);
            key = fmt::format("{} = {} {}", e.keyword,
                              format_significant(second.shown(r->varied[1].value)), second.unit);
        }
        auto it = std::find_if(curves.begin(), curves.end(),
                               [&](const auto& c) { return c.first == key; });
        if (it == curves.end())
            curves.push_back({key, {r}});
        else
            it->second.push_back(r);
    }
    return curves;
}

// A quantity that does not vary over the sweep says so in its panel's title.
void mark_constant_panels(plot::Figure& f) {
    for (plot::Panel& p : f.panels) {
        double lo = p.series.front().y.front(), hi = lo;
        for (const auto& s : p.series)
            for (const double y : s.y) {
                lo = std::min(lo, y);
                hi = std::max(hi, y);
            }
        if (hi - lo <= 1e-9 * std::max(std::abs(hi), std::abs(lo)))
            p.title += " — constant over the sweep";
    }
}

} // namespace

plot::Figure batch_figure(const std::vector<studies::BatchRow>& rows) {
    using studies::BatchRow;
    std::vector<const BatchRow*> ok;
    for (const auto& r : rows)
        if (r.ok())
            ok.push_back(&r);
    if (ok.empty())
        throw std::runtime_error("--plot: no row of the batch ran");
    const bool swept = std::all_of(ok.begin(), ok.end(), [&](const BatchRow* r) {
        return !r->varied.empty() &&
               r->varied.front().parameter == ok.front()->varied.front().parameter;
    });
    if (!swept)
        return batch_bars_figure(ok);
    plot::Figure f;
    f.title = "batch";
    const core::StudyParameter p1 = ok.front()->varied.front().parameter;
    const StudyDisplay first = study_display(p1); // the units the case's reader writes: t, m
    const std::string x_label =
        fmt::format("{} [{}]", core::study_parameter_entry(p1).name, first.unit);
    const std::string fu = force_unit(ok.front()->dimension());
    auto panel = [&](std::string title, std::string y_label) {
        return plot::Panel{
            std::move(title), x_label, std::move(y_label), {}, {}, false, false, true};
    };
    plot::Panel force = panel("peak impact force F_f", "F_f [" + fu + "]");
    plot::Panel pen = panel("penetration at the end of the first wave", "penetration S [m]");
    plot::Panel dur = panel("first-wave duration", "duration [ms]");
    plot::Panel slab = panel("peak force transmitted to the slab F_t (where the model applies)",
                             "F_t [" + fu + "]");
    // Points outside what a model covers, marked on their own panel.
    plot::Series extrapolated{
        "F_t extrapolated (outside the calibrated range)", {}, {}, plot::Series::Style::Points};
    plot::Series reaches{
        "the block reaches the slab (S ≥ T, no F_t)", {}, {}, plot::Series::Style::Points};
    for (const auto& [label, members] : batch_curves(ok)) {
        plot::Series a{label, {}, {}, plot::Series::Style::Line}, b = a, c = a, d = a;
        for (const BatchRow* r : members) {
            const double x = first.shown(r->varied.front().value);
            a.x.push_back(x);
            a.y.push_back(units::to_kN(r->summary->peak_force));
            b.x.push_back(x);
            b.y.push_back(r->summary->penetration_at_end);
            c.x.push_back(x);
            c.y.push_back(units::to_ms(r->summary->first_wave_duration));
            if (r->slab && r->slab->valid) {
                d.x.push_back(x);
                d.y.push_back(units::to_kN(r->slab->peak_transmitted_force));
                if (r->slab->extrapolated) {
                    extrapolated.x.push_back(x);
                    extrapolated.y.push_back(d.y.back());
                }
            } else if (r->slab) {
                reaches.x.push_back(x);
                reaches.y.push_back(b.y.back());
            }
        }
        if (!d.x.empty())
            slab.series.push_back(d);
        force.series.push_back(a);
        pen.series.push_back(b);
        dur.series.push_back(c);
    }
    if (!extrapolated.x.empty())
        slab.series.push_back(extrapolated);
    if (!reaches.x.empty())
        pen.series.push_back(reaches);
    f.panels = {force, pen, dur};
    if (!slab.series.empty())
        f.panels.push_back(slab);
    mark_constant_panels(f);
    return f;
}

namespace {

// A histogram as a stepped line of the share of the samples per bin [%], forces in kN.
plot::Series histogram_series(std::string label, const studies::OutputDistribution& d) {
    plot::Series s{std::move(label), {}, {}, plot::Series::Style::Line};
    const studies::Histogram& h = d.histogram;
    const double n = static_cast<double>(d.samples);
    s.x.push_back(units::to_kN(h.low));
    s.y.push_back(0.0);
    for (std::size_t k = 0; k < h.counts.size(); ++k) {
        const double share = 100.0 * static_cast<double>(h.counts[k]) / n;
        const double kd = static_cast<double>(k);
        for (const double edge : {h.low + h.width * kd, h.low + h.width * (kd + 1.0)}) {
            s.x.push_back(units::to_kN(edge));
            s.y.push_back(share);
        }
    }
    s.x.push_back(s.x.back());
    s.y.push_back(0.0);
    return s;
}

plot::Series exceedance_series(std::string label, const studies::OutputDistribution& d) {
    plot::Series s{std::move(label), {}, {}, plot::Series::Style::Line};
    for (std::size_t i = 0; i < d.exceedance.value.size(); ++i) {
        s.x.push_back(units::to_kN(d.exceedance.value[i]));
        s.y.push_back(d.exceedance.probability[i]);
    }
    return s;
}

} // namespace

plot::Figure uncertainty_figure(const studies::MonteCarloDistributions& d, core::Dimension dim) {
    const std::string fu = force_unit(dim);
    plot::Panel hist{
        fmt::format("distribution of the peak forces over {} samples", d.peak_force.samples),
        "force [" + fu + "]",
        "share of the samples per bin [%]",
        {histogram_series("F_f on the block", d.peak_force)},
        {},
        false,
        false};
    plot::Panel exceed{"exceedance: the probability that the force is at least x",
                       "force x [" + fu + "]",
                       "P(force ≥ x)",
                       {exceedance_series("F_f on the block", d.peak_force)},
                       {},
                       false,
                       true,
                       false};
    if (d.transmitted_force) {
        const std::string label =
            d.transmitted_force->above_all > 0
                ? fmt::format("F_t on the slab ({} samples reach the slab: above every F_t)",
                              d.transmitted_force->above_all)
                : "F_t on the slab";
        hist.series.push_back(histogram_series("F_t on the slab", *d.transmitted_force));
        exceed.series.push_back(exceedance_series(label, *d.transmitted_force));
    }
    plot::Figure f;
    f.title = "Monte Carlo";
    f.panels = {hist, exceed};
    return f;
}

} // namespace rockshed::report
