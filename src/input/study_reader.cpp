// [sweep] and [uncertainty] of a case file, on the model part read from the same
// document (case_reader.cpp).
#include "rockshed/input/study.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/input/case_file.hpp"
#include "rockshed/input/case_schema.hpp"
#include "rockshed/input/toml_reader.hpp"

#include <fmt/format.h>

#include <cmath>

namespace rockshed::input {

const std::vector<ChoiceKeyword<MonteCarloSlabModels>>& monte_carlo_slab_models_table() {
    static const std::vector<ChoiceKeyword<MonteCarloSlabModels>> table = {
        {MonteCarloSlabModels::Both, "both"},
        {MonteCarloSlabModels::FiniteCushion, "finite_cushion"},
        {MonteCarloSlabModels::TransmittedForce, "transmitted_force"}};
    return table;
}

std::string_view keyword(MonteCarloSlabModels m) {
    return keyword_in(monte_carlo_slab_models_table(), m);
}

namespace {

using core::StudyParameter;

constexpr auto max_axis_points = static_cast<std::size_t>(max_sweep_axis_points);
constexpr std::size_t max_sweep_points = 1000000;

std::vector<std::string> parameter_keywords() {
    std::vector<std::string> out;
    for (const auto& e : core::study_parameter_table())
        out.emplace_back(e.keyword);
    return out;
}

const core::StudyParameterEntry& entry_of(const std::string& keyword) {
    for (const auto& e : core::study_parameter_table())
        if (e.keyword == keyword)
            return e;
    throw std::logic_error("unknown study parameter " + keyword);
}

// A parameter must exist for the case's block.
void check_applies(const TableReader& table, const std::string& key,
                   const core::StudyParameterEntry& e, const Case& c) {
    // A block sized from its mass has no dimension of its own to vary.
    if (c.sizing.rule != core::BlockSizing::Rule::Fixed && e.table == "block" &&
        e.kind != StudyParameter::Mass)
        throw table.error(key, fmt::format("\"{}\": the block's size follows from its mass and "
                                           "rock_density ({}): vary the mass",
                                           e.keyword,
                                           c.sizing.rule == core::BlockSizing::Rule::Envelope
                                               ? "posture = \"envelope\""
                                               : "size_from_mass = true"));
    if (core::applies_to(e.kind, c.shape.kind))
        return;
    const auto& shape = core::shape_entry(c.shape.kind);
    throw table.error(key, fmt::format("\"{}\" is not a parameter of shape \"{}\" (it reads: {})",
                                       e.keyword, shape.keyword, fmt::join(shape.keys, ", ")));
}

// ---------------------------------------------------------------- [sweep]

SweepAxis read_axis(TableReader& t, const Case& c) {
    SweepAxis axis;
    const auto& e = entry_of(t.one_of("parameter"));
    check_applies(t, "parameter", e, c);
    axis.parameter = e.kind;
    const std::string unit(e.case_unit);
    const Range range = physical_range(e);
    const bool listed = t.has("values");
    const bool ranged = t.has("from") || t.has("to") || t.has("steps");
    if (listed && ranged)
        throw t.error("values", "give either values or from/to/steps, not both");
    if (listed) {
        axis.values = t.number_list("values", unit, range);
        if (axis.values.empty())
            throw t.error("values", "needs at least one value");
        if (axis.values.size() > max_axis_points)
            throw t.error("values", fmt::format("at most {} values", max_axis_points));
    } else if (ranged) {
        const double from = t.number("from", unit, range);
        const double to = t.number("to", unit, range);
        const long long steps = t.integer("steps");
        const std::string spacing = t.optional_one_of("spacing").value_or("linear");
        if (from == to)
            throw t.error("to", fmt::format("must differ from from = {} {}", from, unit));
        if (spacing == "log" && !(from > 0.0 && to > 0.0))
            throw t.error("spacing", "\"log\" needs from and to > 0");
        for (long long i = 0; i < steps; ++i) {
            const double f = static_cast<double>(i) / static_cast<double>(steps - 1);
            // Ends exact; log spacing is geometric between them.
            double x = spacing == "log" ? from * std::pow(to / from, f) : from + (to - from) * f;
            if (i == steps - 1)
                x = to;
            axis.values.push_back(x);
        }
    } else {
        throw t.error("", "missing: give values = [...] or from, to and steps");
    }
    t.finish(listed ? "with values = [...]" : "with from, to and steps");
    return axis;
}

Sweep read_axes(TableReader& sweep, const Case& c) {
    Sweep s;
    auto second = sweep.optional_table("second");
    s.axes.push_back(read_axis(sweep, c));
    if (second) {
        s.axes.push_back(read_axis(*second, c));
        const auto a = s.axes[0].parameter, b = s.axes[1].parameter;
        if (a == b)
            throw second->error("parameter", "sweeps the same parameter as [sweep]");
        if ((a == StudyParameter::Height && b == StudyParameter::Velocity) ||
            (a == StudyParameter::Velocity && b == StudyParameter::Height))
            throw second->error("parameter", "height and velocity both set v0: sweep one of them");
        if (s.size() > max_sweep_points)
            throw second->error(
                "", fmt::format("the grid has {} points; at most {}", s.size(), max_sweep_points));
    }
    return s;
}

// ---------------------------------------------------------------- [uncertainty]

// normal | lognormal | uniform over a value in the table's unit (case units, the schema's
// unit of "mean"), converted to SI by `si`.
core::Distribution read_distribution(TableReader& t, double si, std::optional<double> nominal,
                                     UncertainInputDescription& d) {
    const std::string unit(t.spec()->key("mean")->unit());
    const std::string kind = t.one_of("distribution");
    const std::string context = fmt::format("with distribution = \"{}\"", kind);
    if (kind == "uniform") {
        const double lo = t.number("low");
        const double hi = t.number("high");
        if (!(hi > lo))
            throw t.error("high", fmt::format("must be > low = {} {}", lo, unit));
        d.distribution = fmt::format("uniform on [{}, {}] {}", lo, hi, unit);
        t.finish(context);
        return core::Distribution::uniform(lo * si, hi * si);
    }
    const auto mean_given = t.optional_number("mean");
    if (!mean_given && !nominal)
        throw t.error("mean", "missing: the case gives no value to centre the distribution on");
    const double mean = mean_given.value_or(nominal.value_or(0.0));
    const bool has_std = t.has("std"), has_cov = t.has("cov");
    if (has_std == has_cov)
        throw t.error(has_cov ? "cov" : "std",
                      "give either std (in " + unit + ") or cov (std/mean), one of them");
    const double sd = has_std ? t.number("std") : t.number("cov") * std::fabs(mean);
    d.distribution = fmt::format("{}(mean {:g}, std {:g}) {}{}", kind, mean, sd, unit,
                                 mean_given ? "" : " (mean: the case's value)");
    t.finish(context);
    return in_table(t, [&] {
        return kind == "normal" ? core::Distribution::normal(mean * si, sd * si)
                                : core::Distribution::lognormal(mean * si, sd * si);
    });
}

// The case's density measure as a function of its density, when the case derived it
// from its densities (the densest cushion it allows bounds the density draws).
std::optional<core::DensityMeasure> density_measure(const Case& c) {
    const DensityMeasures& dm = c.density_measures;
    core::DensityMeasure m;
    if (dm.max_dry_density && (c.wave_speed.kind != WaveSpeedKind::Regression ||
                               c.wave_speed.predictor == DensityPredictor::Dc)) {
        m.kind = core::DensityMeasure::Kind::Dc;
        m.max_dry_density = *dm.max_dry_density;
        return m;
    }
    if (dm.grain_density && dm.min_void_ratio && dm.max_void_ratio) {
        m.kind = core::DensityMeasure::Kind::Dr;
        m.grain_density = *dm.grain_density;
        m.min_void_ratio = *dm.min_void_ratio;
        m.max_void_ratio = *dm.max_void_ratio;
        return m;
    }
    return std::nullopt;
}

// [uncertainty.correlation] variables = "density, wave_speed", matrix = [[1, 0.6], [0.6, 1]].
core::InputCorrelation read_correlation(TableReader& t, const core::UncertaintyModel& m) {
    core::InputCorrelation r;
    const std::string list = t.string("variables");
    std::size_t start = 0;
    while (start <= list.size()) {
        const std::size_t comma = std::min(list.find(',', start), list.size());
        std::string name = list.substr(start, comma - start);
        name.erase(0, name.find_first_not_of(" \t"));
        name.erase(name.find_last_not_of(" \t") + 1);
        const auto& table = core::study_parameter_table();
        const auto e = std::find_if(table.begin(), table.end(),
                                    [&](const auto& x) { return x.keyword == name; });
        if (e == table.end())
            throw t.error("variables", fmt::format("\"{}\" is not a study parameter (one of {})",
                                                   name, fmt::join(parameter_keywords(), ", ")));
        r.variables.push_back(e->kind);
        start = comma + 1;
    }
    for (const auto& row : t.number_rows("matrix", r.variables.size()))
        r.matrix.insert(r.matrix.end(), row.begin(), row.end());
    t.finish();
    if (r.matrix.size() != r.variables.size() * r.variables.size())
        throw t.error("matrix", fmt::format("needs {} rows of {}, one per variable",
                                            r.variables.size(), r.variables.size()));
    // The checks of the run (each variable an uncertain input, a correlation matrix) here,
    // where they can name the key.
    in_table(t, [&] { (void)core::correlation_cholesky(r.matrix, r.variables.size()); });
    for (const auto p : r.variables)
        if (std::none_of(m.inputs.begin(), m.inputs.end(),
                         [&](const auto& in) { return in.parameter == p; }))
            throw t.error("variables",
                          fmt::format("\"{}\" is not an uncertain input with a distribution "
                                      "([uncertainty.{}])",
                                      core::study_parameter_entry(p).keyword,
                                      core::study_parameter_entry(p).keyword));
    return r;
}

// Vσ from the case's own regression ([cushion] wave_speed = { data, material, predictor, value }).
core::WaveSpeedRegressionInput read_regression(TableReader& t, const Case& c,
                                               UncertainInputDescription& d, bool u_has_density) {
    if (c.wave_speed.kind != WaveSpeedKind::Regression)
        throw t.error("distribution",
                      "\"regression\" needs [cushion] wave_speed given as a regression table "
                      "(data, material, predictor, value)");
    core::WaveSpeedRegressionInput reg;
    const std::string scatter = t.optional_one_of("scatter").value_or("student_t");
    reg.scatter = scatter == "normal" ? core::WaveSpeedRegressionInput::Scatter::Normal
                  : scatter == "none" ? core::WaveSpeedRegressionInput::Scatter::None
                                      : core::WaveSpeedRegressionInput::Scatter::StudentT;
    reg.predictor = c.wave_speed.predictor_value;
    reg.from_density = density_measure(c);
    reg.allow_extrapolation = c.wave_speed.allow_extrapolation;
    reg.predictor_name = std::string(keyword(c.wave_speed.predictor));
    std::string predictor_text =
        reg.from_density && u_has_density
            ? fmt::format("{} from each sample's density ({})", keyword(c.wave_speed.predictor),
                          reg.from_density->kind == core::DensityMeasure::Kind::Dc
                              ? fmt::format("100 ρ/ρ_max, ρ_max = {:g} kg/m³",
                                            reg.from_density->max_dry_density)
                              : std::string("from the void ratios"))
            : fmt::format("{} = {:g} %", keyword(c.wave_speed.predictor), reg.predictor);
    if (auto x = t.optional_table("predictor")) {
        if (reg.from_density && u_has_density)
            throw x->error("", fmt::format("{} follows the uncertain [uncertainty.density] here "
                                           "({} from [cushion] density): give one of them",
                                           keyword(c.wave_speed.predictor),
                                           keyword(c.wave_speed.predictor_origin)));
        UncertainInputDescription xd;
        reg.predictor_distribution = read_distribution(*x, 1.0, c.wave_speed.predictor_value, xd);
        predictor_text = fmt::format("{} ~ {}", keyword(c.wave_speed.predictor), xd.distribution);
    }
    t.finish("with distribution = \"regression\"");
    // The line the case reader fitted to the case's data file.
    reg.fit = c.wave_speed.fit;
    const double dx = reg.predictor - reg.fit.x_mean;
    const double se = reg.fit.residual_se *
                      std::sqrt(1.0 + 1.0 / static_cast<double>(reg.fit.n) + dx * dx / reg.fit.sxx);
    const std::string scatter_text =
        scatter == "none"     ? "no scatter"
        : scatter == "normal" ? fmt::format("normal scatter, s_pred = {:.2f} m/s", se)
                              : fmt::format("Student t scatter (ν = {}), s_pred = {:.2f} m/s",
                                            reg.fit.degrees_of_freedom(), se);
    d.distribution = fmt::format("regression Vσ = {:.2f} + {:.4f}·{} m/s ({} points, {}), {}; {}",
                                 reg.fit.intercept, reg.fit.slope, keyword(c.wave_speed.predictor),
                                 reg.fit.n, c.wave_speed.data_file, scatter_text, predictor_text);
    return reg;
}

UncertaintyStudy read_inputs(TableReader& u, const Case& c) {
    UncertaintyStudy s;
    s.file = u.file();
    s.line = u.line_of("");
    s.settings.samples = static_cast<std::size_t>(u.integer("samples"));
    s.settings.seed = static_cast<std::uint64_t>(u.integer_or("seed", 1));
    s.settings.confidence = u.number_or("confidence", 0.95);
    const std::string slab = u.optional_one_of("slab_models").value_or("both");
    for (const auto& e : monte_carlo_slab_models_table())
        if (e.keyword == slab)
            s.slab_models = e.value;
    s.settings.transmitted_force = s.slab_models != MonteCarloSlabModels::FiniteCushion;
    s.settings.finite_cushion = s.slab_models != MonteCarloSlabModels::TransmittedForce;
    s.solver = c.solver;
    if (c.solver.integrator == core::Integrator::Adaptive) {
        // 1e-6 gives the peak force to ~1e-6 (bench/results/model.md), far below the
        // sampling error of any Monte Carlo here, at about half the cost of 1e-10.
        s.solver.rtol = u.number_or("rtol", 1e-6);
    } else if (u.has("rtol")) {
        throw u.error("rtol", "applies to integrator = \"adaptive\" only");
    }
    s.solver.output_interval = 0.0;
    s.inputs.sizing = c.sizing; // a drawn mass resizes the block as a swept one does
    if (const auto m = density_measure(c))
        s.inputs.density_limit = m->max_density(); // ρ above the densest the measure allows
    for (const auto& e : core::study_parameter_table()) {
        const std::string key(e.keyword);
        auto t = u.optional_table(key);
        if (!t)
            continue;
        check_applies(u, key, e, c);
        UncertainInputDescription d;
        d.keyword = key;
        if (e.kind == StudyParameter::WaveSpeed && t->has("floor"))
            s.inputs.wave_speed_floor = t->number("floor");
        if (e.kind == StudyParameter::WaveSpeed && t->has("distribution") &&
            t->raw().get("distribution")->value_or(std::string()) == "regression") {
            (void)t->string("distribution");
            s.inputs.wave_speed_regression = read_regression(*t, c, d, u.has("density"));
        } else {
            const core::Distribution dist =
                read_distribution(*t, e.si_per_case_unit, case_value(c, e.kind), d);
            d.mean = dist.mean() / e.si_per_case_unit;
            d.stddev = dist.stddev() / e.si_per_case_unit;
            s.inputs.inputs.push_back({e.kind, dist});
        }
        s.described.push_back(std::move(d));
    }
    if (auto r = u.optional_table("correlation"))
        s.inputs.correlation = read_correlation(*r, s.inputs);
    const bool h = u.has("height"), v = u.has("velocity");
    if (h && v)
        throw u.error("velocity", "height and velocity both set v0: give one of them");
    u.finish();
    if (s.described.empty())
        throw u.error(
            "", fmt::format("no uncertain input: add a table [uncertainty.NAME] for one of {}",
                            fmt::join(parameter_keywords(), ", ")));
    return s;
}

} // namespace

std::optional<double> case_value(const Case& c, StudyParameter p) {
    const auto& m = c.impact_model;
    const auto& s = c.shape;
    switch (p) {
    case StudyParameter::Mass:
        return m.mass;
    case StudyParameter::Height:
        return c.fall_height;
    case StudyParameter::Velocity:
        return m.impact_velocity;
    case StudyParameter::Density:
        return m.density;
    case StudyParameter::WaveSpeed:
        return m.wave_speed;
    case StudyParameter::Thickness:
        return m.thickness;
    case StudyParameter::Diameter:
        return s.diameter;
    case StudyParameter::EdgeRadius:
        return s.edge_radius;
    case StudyParameter::CapRadius:
        return s.cap_radius;
    case StudyParameter::CapHeight:
        return s.cap_height;
    case StudyParameter::ApexAngle:
        return units::rad_to_deg(s.apex_angle);
    }
    return std::nullopt;
}

std::optional<Sweep> read_sweep(const CaseDocument& doc, const Case& c) {
    TableReader root = doc.root();
    auto sweep = root.optional_table("sweep");
    if (!sweep)
        return std::nullopt;
    return read_axes(*sweep, c);
}

std::optional<UncertaintyStudy> read_uncertainty(const CaseDocument& doc, const Case& c) {
    TableReader root = doc.root();
    auto u = root.optional_table("uncertainty");
    if (!u)
        return std::nullopt;
    return read_inputs(*u, c);
}

} // namespace rockshed::input
