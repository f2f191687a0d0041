#pragma once
// What the reports of the parameter studies share (batch_report.cpp, uncertainty_report.cpp).

namespace rockshed::report {

/// The model the studies run, as their JSON names it.
inline constexpr const char* study_model_line =
    "seed paper Sect. 5.1: sigma = rho*Vsigma*v, F = sigma*A'(S); first (main) wave only";

} // namespace rockshed::report
