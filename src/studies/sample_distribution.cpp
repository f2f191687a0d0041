// Histograms and exceedance curves of Monte Carlo outputs (for the figures).
#include "rockshed/studies/sample_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rockshed::studies {

OutputDistribution output_distribution(std::vector<double> values, std::size_t above_all,
                                       std::size_t bins, std::size_t points) {
    if (values.empty() || bins < 1 || points < 2)
        throw std::invalid_argument("output_distribution: needs a value, a bin and 2 points");
    std::sort(values.begin(), values.end());
    OutputDistribution d;
    d.above_all = above_all;
    d.samples = values.size() + above_all;
    Histogram& h = d.histogram;
    h.low = values.front();
    h.width = (values.back() - values.front()) / static_cast<double>(bins);
    h.counts.assign(h.width > 0.0 ? bins : 1, 0);
    for (const double v : values) {
        const auto k = h.width > 0.0 ? static_cast<std::size_t>((v - h.low) / h.width) : 0;
        ++h.counts[std::min(k, h.counts.size() - 1)]; // the largest value closes the last bin
    }
    // P(X ≥ values[i]) = (n − i)/n (Weibull's plotting position for the ascending order i),
    // at ranks n − i spaced evenly in log from n down to the last value's.
    const double n = static_cast<double>(d.samples);
    const double last = static_cast<double>(above_all + 1);
    std::size_t previous = values.size();
    for (std::size_t j = 0; j < points; ++j) {
        const double rank =
            n * std::pow(last / n, static_cast<double>(j) / (static_cast<double>(points) - 1.0));
        const auto i = static_cast<std::size_t>(
            std::clamp(std::llround(n - rank), 0LL, static_cast<long long>(values.size()) - 1));
        if (i == previous)
            continue;
        previous = i;
        d.exceedance.value.push_back(values[i]);
        d.exceedance.probability.push_back((n - static_cast<double>(i)) / n);
    }
    return d;
}

MonteCarloDistributions monte_carlo_distributions(const core::MonteCarloResult& r, std::size_t bins,
                                                  std::size_t points) {
    if (r.outputs.empty())
        throw std::invalid_argument("monte_carlo_distributions: the Monte Carlo kept no samples");
    std::vector<double> ff, ft;
    std::size_t with_thickness = 0;
    for (const core::SampleOutput& o : r.outputs) {
        ff.push_back(o.peak_force);
        if (o.thickness > 0.0)
            ++with_thickness;
        if (o.peak_transmitted_force)
            ft.push_back(*o.peak_transmitted_force);
    }
    MonteCarloDistributions out{output_distribution(std::move(ff), 0, bins, points), std::nullopt};
    if (with_thickness > 0 && !ft.empty()) // samples without a bounded F_t rank above all
        out.transmitted_force =
            output_distribution(std::move(ft), with_thickness - ft.size(), bins, points);
    return out;
}

} // namespace rockshed::studies
