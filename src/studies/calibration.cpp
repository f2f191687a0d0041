// `dem calibrate`: both definitions of Vσ on a case's calibration scenes, and the k_n
// search for a target.
#include "rockshed/studies/calibration.hpp"

namespace rockshed::studies {

CalibrationResult run_calibration(const SceneCase& c, const PackingSource& packings,
                                  const dem::CalibrationCallbacks& callbacks) {
    const dem::CalibrationScenes scenes = calibration_scenes(c);
    const dem::Packing packing = packings(c.packing);
    CalibrationResult r;
    r.calibration = dem::calibrate_wave_speed(scenes, packing, c.world, callbacks);
    if (c.calibration.target_wave_speed)
        r.search = dem::find_stiffness_for_wave_speed(*c.calibration.target_wave_speed,
                                                      c.calibration.definition, scenes, packing,
                                                      c.world, c.calibration.search, callbacks);
    return r;
}

} // namespace rockshed::studies
