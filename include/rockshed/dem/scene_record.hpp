#pragma once
// A block scene as any engine can run it: the setup (where the block is, which bodies
// the probe reads, how the base is binned), the record of the run (the step and sample
// series), where the run ends, and the summary made of the record by the read-outs of
// scene_samples.hpp. The embedded DEM (run_scene) and an external engine (rockshed::lammps,
// which writes the run for LAMMPS and reads its output back) share all four, so the same
// series give the same DemRunSummary.
#include "rockshed/dem/scene.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace rockshed::dem {

/// The scene before its first step: what run_scene builds on the packing.
struct SceneSetup {
    SceneInfo info; ///< as run_scene reports it (block, cushion, time steps, dashpots)
    BodyDef block;  ///< the placed block: motion (free or kinematic) and vy = −v0 set
    /// Bodies of the packing (Packing::bodies order) with the role Base, and with the
    /// roles LeftWall / RightWall.
    std::vector<std::uint32_t> base, walls;
    std::vector<std::uint32_t> base_bin; ///< bin of each base body (as `base`)
    std::size_t base_bins = 0;           ///< bins along x
    double base_bin_width = 0.0;         ///< [m], the first bin from x = 0
    double contact_level = 0.0;          ///< y where S = 0 [m]
    double end_penetration = 0.0;        ///< constant velocity: the S where the run ends [m]
    std::vector<std::string> warnings;   ///< check_scene's
};

/// The setup run_scene makes (check_scene, the block placed `gap` above the highest grain
/// under it, the base bins). Throws what run_scene throws for a bad scene.
SceneSetup setup_scene(const SceneParams& params, const core::BlockProfile& envelope,
                       const Packing& packing, const WorldSettings& world);

/// What a run recorded, whichever engine stepped it.
struct SceneRecord {
    std::vector<DemSample> samples; ///< interval means and states; averages not yet filled
    std::vector<StepForces> steps;  ///< every step from the start
    BaseForceBins base_force;       ///< one row per sample; average_half_width not set
    std::size_t contact_step = 0;   ///< index in `steps` of the first contact
    double contact_time = 0.0;      ///< run time of the first contact (t = 0) [s]
    double impact_x = 0.0;          ///< the block's centre x at the first contact [m]
    double impulse = 0.0;           ///< ∫ F_f dt by the trapezoid [N·s/m]
};

/// How the record ends: the block's state and why.
struct RecordEnd {
    double block_mass = 0.0;   ///< M of the body of discs [kg]
    double end_velocity = 0.0; ///< block velocity at the end, downward positive [m/s]
    double end_time = 0.0;     ///< run time at the end [s]
    std::string reason;        ///< why the run stopped (DemRunSummary::end_reason)
    bool capped = false;       ///< stopped by a cap before its end criterion (a warning)
    std::string cap;           ///< the cap's words for that warning
};

/// Where the stop rule of run_scene ends a series of samples (after the first contact,
/// t from it; `contact_time` the run time of t = 0): the number of samples it keeps, and
/// its reason; `stopped` false if the rule never fires on the series.
struct SceneStop {
    std::size_t samples = 0;
    bool stopped = false;
    bool max_duration = false; ///< stopped by max_duration (a warning in run_scene)
    std::string reason;
};
SceneStop find_scene_end(const std::vector<DemSample>& samples, double contact_time,
                         const SceneParams& params, double end_penetration);

/// The summary of a record (the moving average, the peaks, the waves, the wave speeds,
/// the base spread, the momentum balance) into `result`, whose `scene` is the setup's
/// info; the record's series become result.samples and result.base_force. The hard-case
/// statistics and the runtime are the engine's to fill.
void summarize_scene(DemRunResult& result, SceneRecord record, const SceneParams& params,
                     const core::BlockProfile& envelope, const Packing& packing,
                     const WorldSettings& world, const RecordEnd& end);

} // namespace rockshed::dem
