// The draws of one Monte Carlo sample's inputs: each within its physical range, the
// correlated ones by the copula, Vσ above the floor (uncertainty_sampling.hpp).
#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"
#include "uncertainty_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace rockshed::core::uncertainty_detail {

/// The uncertain inputs must be parameters of the shape, each given once, Vσ either
/// as a distribution or by the regression, and not both height and velocity.
void check_uncertain_inputs(const ShapeParameters& shape, const UncertaintyModel& inputs) {
    for (std::size_t a = 0; a < inputs.inputs.size(); ++a) {
        const StudyParameter pa = inputs.inputs[a].parameter;
        const auto& ea = study_parameter_entry(pa);
        if (!applies_to(pa, shape.kind))
            throw ParameterError(std::string(ea.keyword),
                                 "is not a parameter of shape \"" +
                                     std::string(shape_entry(shape.kind).keyword) + "\"");
        if (pa == StudyParameter::WaveSpeed && inputs.wave_speed_regression)
            throw ParameterError("wave_speed",
                                 "is given both as a distribution and by the regression");
        for (std::size_t b = a + 1; b < inputs.inputs.size(); ++b) {
            const StudyParameter pb = inputs.inputs[b].parameter;
            if (pb == pa)
                throw ParameterError(std::string(ea.keyword), "is given twice");
            const bool vh = (pa == StudyParameter::Height && pb == StudyParameter::Velocity) ||
                            (pa == StudyParameter::Velocity && pb == StudyParameter::Height);
            if (vh)
                throw ParameterError("velocity", "give height or velocity as uncertain, not both");
        }
    }
}

/// Whether a draw of `p` is kept: within its physical range (else counted in
/// `rejected`) and, for the density, at most `density_limit` (else in `above`).
bool keep_draw(StudyParameter p, double x, double density_limit, std::uint32_t& rejected,
               std::uint32_t& above) {
    const auto& e = study_parameter_entry(p);
    if (!e.contains(x / e.si_per_case_unit)) {
        ++rejected;
        return false;
    }
    if (p == StudyParameter::Density && x > density_limit) {
        ++above;
        return false;
    }
    return true;
}

namespace {

std::string no_draw(const StudyParameterEntry& e, std::size_t sample) {
    return "Monte Carlo sample " + std::to_string(sample) + ": no draw of " +
           std::string(e.keyword) + " within its physical range in " +
           std::to_string(max_attempts) + " attempts";
}

/// A draw of `in` within its parameter's physical range (redrawn up to max_attempts).
double draw_in_range(const UncertainInput& in, SampleStream& rng, std::size_t sample,
                     std::uint32_t& rejected, double density_limit, std::uint32_t& above) {
    const auto& e = study_parameter_entry(in.parameter);
    double x = 0.0;
    redraw_until_kept(
        [&] {
            x = in.distribution.sample(rng);
            return keep_draw(in.parameter, x, density_limit, rejected, above);
        },
        [&] { return ParameterError(std::string(e.keyword), no_draw(e, sample)); });
    return x;
}

/// Every input of sample i, in input order: the correlated ones by the copula, the others
/// one by one.
std::vector<ParameterValue> draw_inputs(const UncertaintyModel& inputs, const Copula* copula,
                                        SampleStream& rng, std::size_t i, SampleRun& run) {
    const double limit = inputs.density_limit.value_or(std::numeric_limits<double>::infinity());
    std::vector<ParameterValue> values;
    values.reserve(inputs.inputs.size() + 1);
    for (const auto& in : inputs.inputs)
        values.push_back({in.parameter, 0.0});
    if (copula)
        draw_correlated(inputs, *copula, rng, i, values, run);
    for (std::size_t k = 0; k < inputs.inputs.size(); ++k)
        if (!copula ||
            std::find(copula->index.begin(), copula->index.end(), k) == copula->index.end())
            values[k].value =
                draw_in_range(inputs.inputs[k], rng, i, run.rejected, limit, run.above_limit);
    return values;
}

std::string floor_failure(std::size_t sample, double floor) {
    return "Monte Carlo sample " + std::to_string(sample) + ": no draw of Vσ above the floor " +
           num(floor) + " m/s in " + std::to_string(max_attempts) + " attempts";
}

/// A draw of Vσ from the regression (its predictor drawn first), redrawn while not above
/// the floor.
double draw_regression_wave_speed(const WaveSpeedRegressionInput& reg, SampleStream& rng,
                                  std::size_t sample, double floor, std::optional<double> x_given,
                                  SampleRun& run) {
    double vs = 0.0, x = 0.0;
    run.below_floor += redraw_until_kept(
        [&] {
            if (x_given) {
                x = *x_given;
                vs = reg.sample_at(rng, x);
            } else {
                vs = reg.sample(rng, x);
            }
            return vs > floor && std::isfinite(vs);
        },
        [&] { return ParameterError("wave_speed", floor_failure(sample, floor)); });
    run.output.predictor = x;
    run.output.extrapolated = x < reg.fit.x_min || x > reg.fit.x_max;
    return vs;
}

/// v0 of a sample: the last drawn height or velocity, else the case's.
double sample_impact_velocity(const ImpactModel& base, const std::vector<ParameterValue>& values) {
    double v0 = base.impact_velocity;
    for (const auto& pv : values) {
        if (pv.parameter == StudyParameter::Height)
            v0 = std::sqrt(2.0 * units::standard_gravity * pv.value); // as with_parameters
        else if (pv.parameter == StudyParameter::Velocity)
            v0 = pv.value;
    }
    return v0;
}

} // namespace

std::vector<ParameterValue> draw_sample_inputs(const ImpactModel& base,
                                               const UncertaintyModel& inputs, const Copula* copula,
                                               SampleStream& rng, std::size_t i, SampleRun& run) {
    std::vector<ParameterValue> values = draw_inputs(inputs, copula, rng, i, run);
    // The model's front σ = ρ Vσ v runs ahead of the block only while Vσ > v (docs/studies.md).
    const double floor = std::max(sample_impact_velocity(base, values), inputs.wave_speed_floor);
    for (std::size_t k = 0; k < inputs.inputs.size(); ++k) {
        if (inputs.inputs[k].parameter != StudyParameter::WaveSpeed || values[k].value > floor)
            continue;
        // The draw at or below the floor, then each redraw refused, counted.
        run.below_floor +=
            1 + redraw_until_kept(
                    [&] {
                        values[k].value =
                            draw_in_range(inputs.inputs[k], rng, i, run.rejected,
                                          std::numeric_limits<double>::infinity(), run.above_limit);
                        return values[k].value > floor;
                    },
                    [&] { return ParameterError("wave_speed", floor_failure(i, floor)); });
    }
    if (inputs.wave_speed_regression) {
        // A drawn density gives the density measure of a regression derived from it.
        const auto& reg = *inputs.wave_speed_regression;
        std::optional<double> x;
        for (const auto& pv : values)
            if (reg.from_density && pv.parameter == StudyParameter::Density)
                x = reg.from_density->at(pv.value);
        values.push_back(
            {StudyParameter::WaveSpeed, draw_regression_wave_speed(reg, rng, i, floor, x, run)});
    }
    return values;
}

} // namespace rockshed::core::uncertainty_detail
