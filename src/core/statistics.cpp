#include "rockshed/core/statistics.hpp"

#include "rockshed/core/error.hpp"

#include <algorithm>
#include <cmath>

namespace rockshed::core {

double median(std::vector<double> values) {
    if (values.empty())
        throw ParameterError("values", "the median of an empty sample is undefined");
    if (std::any_of(values.begin(), values.end(), [](double v) { return std::isnan(v); }))
        throw ParameterError("values", "the median of a sample with a NaN is undefined");
    const std::size_t n = values.size();
    const auto mid = values.begin() + static_cast<std::ptrdiff_t>(n / 2);
    std::nth_element(values.begin(), mid, values.end());
    if (n % 2 == 1)
        return *mid;
    const double below = *std::max_element(values.begin(), mid); // the lower middle value
    return 0.5 * (below + *mid);
}

} // namespace rockshed::core
