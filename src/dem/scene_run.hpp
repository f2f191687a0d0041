#pragma once
// The stages of a block scene (run_scene in scene.cpp reads as their script):
//   place_block     the block of discs just above the highest grain under it
//   SceneLayout     which bodies are the block, the base and the walls (by role), and
//                   the observation cells of Fig. 7
//   SceneProbe      every step: the forces (StepForces, and the base force in bins
//                   along x) and their trapezoid over the interval; every interval: one
//                   DemSample and one row of BaseForceBins
//   stop_rule       after each sample: whether the run is over, and why
//   step_until_stop the loop of the three, with the callbacks
// The read-outs over the samples are in rockshed/dem/scene_samples.hpp.
#include "rockshed/dem/scene.hpp"
#include "rockshed/dem/scene_record.hpp"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace rockshed::dem::detail {

/// The cells of seed paper Fig. 7 under the block: the row below the excluded
/// uppermost row, the cells lying wholly under the block (or the one under its centre).
struct ObservationCells {
    double y0 = 0.0, y1 = 0.0;                ///< the row [m]
    std::vector<std::pair<double, double>> x; ///< [x0, x1] of each cell [m]
};
/// Throws ParameterError (key cell_size) if the cushion holds fewer than two rows.
ObservationCells observation_cells(double cell_size, double cushion_width, double cushion_thickness,
                                   double x_centre, double block_width);

/// Which bodies the probe reads.
struct SceneLayout {
    std::uint32_t block = 0; ///< the block's body
    std::uint32_t block_first_disc = 0, block_discs = 0;
    std::vector<std::uint32_t> base, walls; ///< bodies with the role Base, LeftWall/RightWall
    std::vector<std::uint32_t> base_bin;    ///< the bin of each base body (as `base`)
    std::size_t base_bins = 0;              ///< bins along x
    double base_bin_width = 0.0;            ///< [m], the first bin from x = 0
    double contact_level = 0.0;             ///< y where S = 0 [m]
    ObservationCells cells;
};

/// The base and wall bodies of the world, by their role; throws ParameterError (key
/// packing) without a base.
void find_boundary(const World& world, SceneLayout& layout);

/// The bins of the base force: [0, W] cut into round(W / bin_width) (at least one) equal
/// bins, each base body in the bin of its centre, the corner discs outside [0, W] in the
/// end bins. Throws ParameterError (key base_bin_width) unless 0 < bin_width <= W.
void bin_base(const World& world, double cushion_width, double bin_width, SceneLayout& layout);

struct PlacedBlock {
    BlockBody block;            ///< as built (a free body), lowest point at contact_level + gap
    double contact_level = 0.0; ///< top of the grains under the block [m]
};
/// The block centred at x_centre, its lowest point `gap` above the highest free disc
/// under it (no initial overlap).
PlacedBlock place_block(const World& world, const BlockSpec& spec, double x_centre, double gap);

/// Reads the forces of a step from the world.
StepForces read_step_forces(const World& world, const SceneLayout& layout);

/// Everything the stepping loop measured (the public record of any engine).
using SteppedRun = SceneRecord;

/// The probe: fed after every step, it keeps the step series, detects the first
/// contact on the block, and integrates the forces over each output interval by the
/// trapezoid (velocity Verlet changes v by Δt (F_n + F_{n+1}) / 2m + g Δt, so the
/// interval means carry the integrator's exact impulse).
class SceneProbe {
  public:
    SceneProbe(const SceneLayout& layout, int steps_per_sample, double time_step);

    /// After each step; true at the step of the first contact, where the sample grid
    /// starts: t = 0 at the last state without contact, and the interval restarts
    /// with this step (the free flight is not sampled).
    bool after_step(const World& world);
    bool in_contact() const { return contact_; }
    int steps_per_sample() const { return steps_per_sample_; }
    const SceneLayout& layout() const { return layout_; }
    /// Ends an interval after the first contact: the means of its steps and the state
    /// at its end, appended to the samples.
    const DemSample& close_interval(const World& world);
    /// Drops the sums of an interval before the first contact.
    void discard_interval();
    const SteppedRun& run() const { return run_; }
    SteppedRun take_run() { return std::move(run_); }

  private:
    double penetration(const World& world) const;
    double observation_stress(const World& world) const;
    void read_base_bins(const World& world); // into bin_now_

    const SceneLayout& layout_;
    int steps_per_sample_;
    double time_step_;
    bool contact_ = false;
    StepForces prev_;                                          // the previous step's forces
    double sum_block_ = 0.0, sum_base_ = 0.0, sum_wall_ = 0.0; // trapezoid sums of the interval
    double interval_max_overlap_ = 0.0;
    // The base bins: this step's forces, the previous step's and the interval's trapezoid
    // sums, per bin [N/m].
    std::vector<double> bin_now_, bin_prev_, bin_sum_;
    SteppedRun run_;
};

/// Why a run ends after a sample.
enum class EndReason {
    None,           ///< not yet: go on
    Duration,       ///< the requested duration
    MaxDuration,    ///< the cap, before the end criterion was met (a warning)
    EndPenetration, ///< constant velocity: S reached the end penetration
    ReboundOver,    ///< free fall: the block moves down again after its rebound
    LeftCushion,    ///< free fall: no force on the block after it moved up
    AtRest,         ///< free fall: |v| < 1 % of v0 after the first wave
};
/// The run's words for it (`end_penetration`: the S of EndPenetration).
std::string end_reason_text(EndReason reason, double end_penetration);

/// What the stop rule remembers between samples.
struct StopState {
    double max_penetration = -1e300; ///< [m]
    double time_of_max = 0.0;        ///< [s] from the first contact
    bool reached_max = false;        ///< the block has stopped going down once
    bool moved_up = false;           ///< and has moved up since
};
/// After each sample (time from the first contact, `run_time` from the start): a
/// given duration ends the run; else max_duration caps it; constant velocity ends at
/// `end_penetration`; free fall ends, once past twice the time of the deepest
/// penetration, when the rebound is over, the block left the cushion or is at rest.
EndReason stop_rule(const DemSample& sample, double run_time, const SceneParams& params,
                    double end_penetration, StopState& state);

/// Steps the world, sampling every `steps_per_sample` steps from the first contact,
/// until the stop rule ends the run (returns why). Throws ComputationError if the block
/// never touches the cushion within max_duration.
EndReason step_until_stop(SceneProbe& probe, World& world, const SceneParams& params,
                          double end_penetration, const RunCallbacks& callbacks);

/// One particle state for the snapshot callback (t from the first contact).
ParticleSnapshot take_snapshot(const World& world, std::uint32_t block, double time);

} // namespace rockshed::dem::detail
