#include "rockshed/dem/scene_fields.hpp"

#include "rockshed/core/table_row.hpp"

#include <stdexcept>
#include <string>

namespace rockshed::dem {

namespace {

// A field reached through a member of SceneParams (or of its block).
#define ROCKSHED_SCENE(member)                                                                     \
    [](const SceneParams& p) { return p.member; }, [](SceneParams& p, double v) { p.member = v; }

std::vector<SceneField> make_table() {
    const core::Range positive = core::Range::positive(),
                      non_negative = core::Range::non_negative();
    return {
        {"velocity", "m/s", positive, "impact or loading velocity", ROCKSHED_SCENE(velocity)},
        {"surface_disc_diameter", "m", positive, "discs of the block's outline (round its edges)",
         ROCKSHED_SCENE(block.surface_disc_diameter)},
        {"surface_spacing_ratio", "", core::Range{0.0, 2.0, false, true},
         "spacing of the outline discs over their diameter",
         ROCKSHED_SCENE(block.surface_spacing_ratio)},
        {"block_height", "m", non_negative, "height of the block of discs",
         ROCKSHED_SCENE(block.block_height)},
        {"interior_spacing", "m", non_negative, "spacing of the block's inner discs",
         ROCKSHED_SCENE(block.interior_spacing)},
        {"min_size_ratio", "", positive, "least D / d_max", ROCKSHED_SCENE(min_size_ratio)},
        {"min_width_ratio", "", positive, "warn when W / D is smaller",
         ROCKSHED_SCENE(min_width_ratio)},
        {"duration", "s", non_negative, "run length (0: automatic)", ROCKSHED_SCENE(duration)},
        {"max_duration", "s", positive, "cap of an automatic run length",
         ROCKSHED_SCENE(max_duration)},
        {"end_penetration", "m", non_negative, "constant velocity: stop at this S (0: automatic)",
         ROCKSHED_SCENE(end_penetration)},
        {"output_interval", "s", positive, "sample interval", ROCKSHED_SCENE(output_interval)},
        {"average_window", "s", non_negative, "moving average the peaks are read from",
         ROCKSHED_SCENE(average_window)},
        {"cell_size", "m", positive, "stress cells", ROCKSHED_SCENE(cell_size)},
        {"observation_penetration", "m", positive, "S at which stresses are read",
         ROCKSHED_SCENE(observation_penetration)},
        {"gap", "m", non_negative, "initial gap above the grains", ROCKSHED_SCENE(gap)},
        {"arrival_threshold", "N/m", positive, "base force rise that marks the wave's arrival",
         ROCKSHED_SCENE(arrival_threshold)},
        {"snapshot_interval", "s", non_negative, "VTK snapshots (0: none)",
         ROCKSHED_SCENE(snapshot_interval)},
    };
}

#undef ROCKSHED_SCENE

} // namespace

const std::vector<SceneField>& scene_field_table() {
    static const std::vector<SceneField> table = make_table();
    return table;
}

const SceneField& scene_field(std::string_view key) {
    if (const SceneField* f = core::find_row(scene_field_table(), &SceneField::key, key))
        return *f;
    throw std::logic_error("no scene field \"" + std::string(key) + "\"");
}

std::string scene_field_requirement(const SceneField& f) {
    return "must be " + f.range.describe(f.unit);
}

} // namespace rockshed::dem
