#pragma once
// The case file's schema: every table and key a case file may hold, with the value
// type, the quantity (and so the unit) and the valid range of every number. It is the
// one place that decides what a case file may contain:
//   - a parsed case file is checked against it before any part is read: unknown tables
//     and keys are errors, with "did you mean" for a near miss in the same table and
//     the table a misplaced key belongs to;
//   - the readers take the unit and the range of a number from it (TableReader);
//   - docs/case-keys.md is generated from it (`markdown()`; a test keeps them equal).
#include "rockshed/core/study_parameters.hpp"
#include "rockshed/input/given_quantity.hpp"
#include "rockshed/input/toml_reader.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rockshed::input {

/// Sizes the schema's ranges bound.
inline constexpr long long max_sweep_axis_points = 100000;
/// Below, the 99 % quantile has no 95 % interval (0.99^n > 2.5 %).
inline constexpr long long min_monte_carlo_samples = 1000;
/// About 0.5 GB of per-sample outputs and sorted copies.
inline constexpr long long max_monte_carlo_samples = 10000000;

/// What a number measures. Case files give numbers in the unit of their quantity: SI,
/// except angles, which are in degrees as the manuals give them.
enum class Quantity {
    Dimensionless, ///< a ratio or a factor
    Count,         ///< an integer: a seed, a number of runs or samples
    Percent,       ///< a density measure (Dr, Dc)
    Length,
    Mass, ///< 2D cases: per metre of depth
    Time,
    Speed,
    Density,
    UnitWeight,
    Pressure,
    Stiffness, ///< contact stiffness of a disc pair
    LineForce, ///< force per metre of depth (2D)
    Angle,
    OfParameter, ///< the unit of the study parameter the table names ([sweep] values)
};

/// A unit a case file may write a quantity in, as a string after the number:
/// `mass = "5 t"` is 5 × 1000 kg.
struct UnitEntry {
    std::string_view symbol; ///< as written after the number: "t", "kN/m2"
    double factor;           ///< case units (the quantity's `unit`) per one of this unit
};

struct QuantityEntry {
    Quantity quantity;
    std::string_view name; ///< "length"
    std::string_view unit; ///< unit of a plain number in the case file and in messages: "m"
    std::vector<UnitEntry> accepted; ///< units a string may carry (empty: a plain number only)
};
/// Every quantity with its unit and the units a case file may write it in: the one
/// table of units (docs/case-keys.md lists it, generated from here).
const std::vector<QuantityEntry>& quantity_table();
std::string_view unit_of(Quantity q);
const QuantityEntry& quantity_entry(Quantity q);
/// The quantity whose case unit is `unit` ("kg" -> Mass); nullopt for "" and unknown units.
std::optional<Quantity> quantity_with_unit(std::string_view unit);
/// "kg, t, g": the units accepted for a quantity, for messages.
std::string accepted_units(Quantity q);
/// A quantity written with its unit ("5 t", "35 deg", "1.6 t/m3") in the quantity's case
/// unit (5000, 35, 1600). Throws std::invalid_argument with a message naming the unit
/// given and the units accepted.
double parse_quantity(std::string_view text, Quantity q);

/// The parts of a case file. Each command reads the parts it needs; [case] goes with
/// every part.
enum class CasePart {
    Title,       ///< [case]
    Model,       ///< [block] [impact] [cushion] [solver] [codes]: the analytical model
    DemCushion,  ///< [dem] [dem.particles] [dem.contact] [dem.packing]
    DemRun,      ///< [dem.scene] [dem.calibration]: a DEM run on the model's block
    DemScene3d,  ///< [dem.scene3d]: the 3D scene through LAMMPS on a 3D case's block
    Sweep,       ///< [sweep] [sweep.second]
    Uncertainty, ///< [uncertainty] [uncertainty.NAME]
};

enum class ValueType {
    Number,
    Integer,
    Boolean,
    String,
    Choice,        ///< a string from `choices`
    NumberList,    ///< [1.0, 2.0]
    NumberRows,    ///< [[0.0, 0.0], [0.5, 0.1]]
    NumberOrTable, ///< a number, or a table of the same name (its own TableSpec)
};

enum class Need {
    Optional,    ///< a default applies
    Required,    ///< always
    Conditional, ///< required by some settings; `doc` says which
};

struct KeySpec {
    std::string key; ///< as written in the case file
    ValueType type = ValueType::Number;
    Quantity quantity = Quantity::Dimensionless;
    Range range; ///< Number, Integer, NumberList
    Need need = Need::Optional;
    std::vector<std::string> choices; ///< Choice
    std::string doc;                  ///< one line, for docs/case-keys.md

    std::string_view unit() const { return unit_of(quantity); }
};

struct TableSpec {
    std::string path; ///< dotted name: "dem.packing"; "" is the root
    CasePart part = CasePart::Title;
    std::string doc;           ///< one line, for docs/case-keys.md
    std::vector<KeySpec> keys; ///< keys with values (sub-tables are TableSpecs of their own)

    const KeySpec* key(std::string_view name) const; ///< nullptr if the table has no such key
    bool has_required_key(std::string_view name) const;
};

class CaseSchema {
  public:
    explicit CaseSchema(std::vector<TableSpec> tables);

    const std::vector<TableSpec>& tables() const { return tables_; }
    /// The table at a dotted path ("" = the root); nullptr if the schema has none.
    const TableSpec* table(std::string_view path) const;
    /// The sub-tables directly under `path`.
    std::vector<const TableSpec*> children(std::string_view path) const;

    /// Unknown tables and keys in a parsed document are errors: the InputError of the
    /// first one (by line) names file, line and key, the known keys or tables of its
    /// table, and a near miss or the table a misplaced key belongs to.
    void check(const toml::table& root, const std::string& file) const;

    /// The Markdown reference of every table and key (docs/case-keys.md), with the
    /// table of units.
    std::string markdown() const;

    /// The keys of one part's tables whose number the file gives as a string with a unit,
    /// in file order (for the reports' echo of the inputs as given).
    std::vector<GivenQuantity> given_with_units(const toml::table& root, CasePart part) const;

  private:
    std::vector<TableSpec> tables_;
};

/// The schema of rockshed's case files.
const CaseSchema& case_schema();

/// The physical range of a study parameter, in case units (the range of its case key).
Range physical_range(const core::StudyParameterEntry& e);

} // namespace rockshed::input
