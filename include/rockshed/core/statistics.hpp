#pragma once
// Order statistics of a sample, shared by the benchmarks and the studies.
#include <vector>

namespace rockshed::core {

/// The median: the middle value of the sorted sample, or the mean of the two middle
/// values when the count is even. Throws ParameterError("values") for an empty sample
/// or a NaN in it.
double median(std::vector<double> values);

} // namespace rockshed::core
