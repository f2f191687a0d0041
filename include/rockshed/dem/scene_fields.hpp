#pragma once
// The numbers of a 2D DEM scene's parameters (SceneParams) in one table: the case
// file's [dem.scene] keys, their schema and their reader (input/case_schema.cpp,
// input/dem_run_case_reader.cpp) and the ranges check_scene() enforces (dem/scene.cpp)
// all iterate it. A new number of the scene is one row here and one member of
// SceneParams; the loading mode, a choice, is read beside the table.
#include "rockshed/core/range.hpp"
#include "rockshed/dem/scene.hpp"

#include <string_view>
#include <vector>

namespace rockshed::dem {

struct SceneField {
    std::string_view key;     ///< the [dem.scene] key, and the key of check_scene()'s errors
    std::string_view unit;    ///< SI unit ("" = dimensionless)
    core::Range range;        ///< what the case file and check_scene() accept (finite values)
    std::string_view meaning; ///< one line for the schema (docs/case-keys.md)
    double (*get)(const SceneParams&) = nullptr;
    void (*set)(SceneParams&, double) = nullptr;
};

/// Every number of [dem.scene], in the order of the schema and the reader (the
/// docs/case-keys.md rows keep it).
const std::vector<SceneField>& scene_field_table();

/// The field of that key; throws std::logic_error for another.
const SceneField& scene_field(std::string_view key);

/// "must be > 0 s": what a field's range asks, as check_scene() and the schema say it.
std::string scene_field_requirement(const SceneField& f);

} // namespace rockshed::dem
