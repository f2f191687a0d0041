#pragma once
// The fields of the packing's parameters in one table: the packing file's text form
// and the key that names it in the cache (dem/packing_io.cpp), the valid ranges that
// validate() checks (dem/packing.cpp), and the case file's [dem.particles] and
// [dem.packing] keys, their schema and their reader (input/case_schema.cpp,
// input/dem_case_reader.cpp) all iterate it. A new field is one row here and one member
// of PackingParams.
#include "rockshed/core/range.hpp"
#include "rockshed/dem/packing.hpp"

#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rockshed::dem {

/// How a field is held and written.
enum class PackingFieldKind {
    Real,      ///< a double, written exactly (round trip)
    Count,     ///< an int
    Flag,      ///< a bool, written 1 | 0
    Seed,      ///< the std::uint64_t seed
    NoTension, ///< the contact's NoTension mode, written by name
};

/// Where a field is given in a case file.
enum class PackingCaseTable { None, Particles, Contact, Packing };

struct PackingField {
    std::string_view name; ///< in the packing file, its cache key, and validate()'s errors
    PackingFieldKind kind = PackingFieldKind::Real;
    std::string_view unit; ///< SI unit of the value ("" = dimensionless)
    /// What validate() accepts (Real and Count fields; absent: checked elsewhere).
    std::optional<core::Range> range;
    PackingCaseTable case_table = PackingCaseTable::None;
    /// The case file's key. Where the field is a friction coefficient μ the case file
    /// gives the angle φ in degrees (μ = tan φ, seed paper Sect. 2.4): `case_angle`.
    std::string_view case_key;
    bool case_angle = false;
    std::string_view meaning; ///< one line for the schema (docs/case-keys.md)
    /// Real, Count and Flag fields as a double (a flag: 1 | 0).
    double (*get)(const PackingParams&) = nullptr;
    void (*set)(PackingParams&, double) = nullptr;
};

/// Every field of PackingParams (with its ContactMaterial), in the order of the packing
/// file's text (which the cache key hashes: keep it).
const std::vector<PackingField>& packing_field_table();

/// The field of that name, or null.
const PackingField* find_packing_field(std::string_view name);

} // namespace rockshed::dem
