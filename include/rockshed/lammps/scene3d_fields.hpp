#pragma once
// The fields of a 3D scene (Scene3dDefinition and its Scene3dBlock) in one table: the
// ranges validate() checks (lammps/scene3d.cpp), the case file's [dem.scene3d] keys, their
// schema and their reader (input/case_schema.cpp, input/dem3d_case_reader.cpp), and the
// case keys that validate()'s errors are reported at, all iterate it. A new number of the
// scene is one row here and one member of the definition. The choices (sides,
// deposition) and the two ways of giving d_max and W (size_ratio, width_ratio) are read
// beside the table.
#include "rockshed/core/range.hpp"
#include "rockshed/lammps/scene3d.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace rockshed::lammps {

/// How a field is held.
enum class Scene3dFieldKind {
    Real,  ///< a double
    Count, ///< an integer (int, or the std::uint32_t seed)
    Flag   ///< a bool (as a double: 1 | 0)
};

/// Where a field's case key is: [dem.scene3d], or the case's model tables.
enum class Scene3dCaseTable { Scene3d, Block, Impact, Cushion };

/// How the [dem.scene3d] reader sets a field.
enum class Scene3dRead {
    Plain,  ///< the key's value as it is (a number, an integer or a flag)
    Special ///< read by its own code: another table, a unit conversion or a default
            ///< that depends on another key (input/dem3d_case_reader.cpp)
};

struct Scene3dField {
    std::string_view name;     ///< validate()'s name of the field ("block.mass"), its errors' key
    std::string_view case_key; ///< the case file's key
    Scene3dCaseTable table = Scene3dCaseTable::Scene3d;
    Scene3dFieldKind kind = Scene3dFieldKind::Real;
    Scene3dRead read = Scene3dRead::Plain;
    std::string_view unit; ///< SI unit of the field ("" = dimensionless)
    /// What validate() accepts (finite values); a Flag: Range::any(). A bound that depends
    /// on another field is checked by validate() beside it and written in `bound`.
    core::Range range;
    /// Non-empty: 0 is also accepted and means this ("automatic": time_step = 0).
    std::string_view zero_means;
    /// The bound that depends on other fields, as the schema writes it (">= 3 d_max").
    std::string_view bound;
    std::string_view meaning; ///< one line for the schema (docs/case-keys.md), its default
    double (*get)(const Scene3dDefinition&) = nullptr;
    void (*set)(Scene3dDefinition&, double) = nullptr;
};

/// Every field of Scene3dDefinition that a case sets or validate() checks, in the order
/// of the schema's [dem.scene3d] rows.
const std::vector<Scene3dField>& scene3d_field_table();

/// The field of that validate() name; throws std::logic_error for another.
const Scene3dField& scene3d_field(std::string_view name);

/// "in (0, 1e+07] kg", "0 (automatic) or in (0, 1] s", "an integer in [1, 20]": what a
/// field's range asks, as validate() and the schema say it.
std::string scene3d_field_requirement(const Scene3dField& f);

/// Whether the field's value `v` is finite and in its range (or 0 where zero_means).
bool scene3d_field_accepts(const Scene3dField& f, double v);

} // namespace rockshed::lammps
