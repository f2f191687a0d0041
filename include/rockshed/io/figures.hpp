#pragma once
// The figures of the reports, as data for rockshed::plot (axes in kN, ms, m).
#include "rockshed/core/impact_model.hpp"
#include "rockshed/io/case.hpp"
#include "rockshed/plot/figure.hpp"

namespace rockshed::io {

/// Force, penetration and velocity against time (three panels).
plot::Figure impact_figure(const Case& c, const core::ImpactResult& r);

} // namespace rockshed::io
