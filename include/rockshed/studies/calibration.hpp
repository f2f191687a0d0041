#pragma once
// `dem calibrate`: the cushion's stress-wave velocity by both definitions (arrival and
// loading, dem/calibration.hpp) on the calibration scenes of a case, and, with a target
// Vσ, the contact stiffness k_n that gives it.
#include "rockshed/dem/calibration.hpp"
#include "rockshed/studies/scene_case.hpp"

#include <optional>

namespace rockshed::studies {

struct CalibrationResult {
    dem::WaveSpeedCalibration calibration;      ///< both definitions, the loading runs, the fit
    std::optional<dem::StiffnessSearch> search; ///< k_n for c.calibration.target_wave_speed
};

/// Runs the calibration scenes (calibration_scenes(c)) on the packing of c.packing and,
/// when the case has a target Vσ, the k_n search from the case's contact law. Throws
/// what the DEM throws.
CalibrationResult run_calibration(const SceneCase& c, const PackingSource& packings,
                                  const dem::CalibrationCallbacks& callbacks = {});

} // namespace rockshed::studies
