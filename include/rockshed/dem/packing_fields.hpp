#pragma once
// The fields of the packing's parameters in one table: the packing file's text form
// and the key that names it in the cache (dem/packing_io.cpp), the valid ranges that
// validate() checks (dem/packing.cpp), and the case file's [dem.particles] and
// [dem.packing] keys, their schema and their reader (input/case_schema.cpp,
// input/dem_case_reader.cpp) all iterate it. A new field is one row here and one member
// of PackingParams.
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

/// The valid values of a real or count field: [lo, hi] with open or closed ends.
struct FieldRange {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool lo_inclusive = true;
    bool hi_inclusive = true;
    bool contains(double x) const {
        return (lo_inclusive ? x >= lo : x > lo) && (hi_inclusive ? x <= hi : x < hi);
    }
    /// "> 0 m", ">= 0", "in [1, 3]", "in (0, 10)".
    std::string describe(std::string_view unit) const;
    static FieldRange positive() {
        return {0.0, std::numeric_limits<double>::infinity(), false, true};
    }
    static FieldRange non_negative() {
        return {0.0, std::numeric_limits<double>::infinity(), true, true};
    }
    static FieldRange closed(double lo, double hi) { return {lo, hi, true, true}; }
    static FieldRange open(double lo, double hi) { return {lo, hi, false, false}; }
};

/// Where a field is given in a case file.
enum class PackingCaseTable { None, Particles, Contact, Packing };

struct PackingField {
    std::string_view name; ///< in the packing file, its cache key, and validate()'s errors
    PackingFieldKind kind = PackingFieldKind::Real;
    std::string_view unit; ///< SI unit of the value ("" = dimensionless)
    /// What validate() accepts (Real and Count fields; absent: checked elsewhere).
    std::optional<FieldRange> range;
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
