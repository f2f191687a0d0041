#pragma once
// A case file is parsed once into a CaseDocument, which checks every table and key name
// against the case schema (input/case_schema.hpp): unknown tables and keys are errors
// whichever command reads the file. The readers of the parts compose on that document;
// a command asks for the parts it needs and gets them in one CaseFile:
//
//   part          tables                                         reader (header)
//   model         [block] [impact] [cushion] [solver] [codes]    read_case (case.hpp)
//   dem_cushion   [dem] [dem.particles] [dem.contact] [dem.packing]
//                                                                read_dem_case (dem_case.hpp)
//   dem_run       model, dem_cushion, [dem.scene] [dem.calibration]
//                                                                read_dem_run_case (dem_run.hpp)
//   sweep         [sweep] [sweep.second]                         read_sweep (study.hpp)
//   uncertainty   [uncertainty] [uncertainty.NAME]               read_uncertainty (study.hpp)
//
// [case] goes with every part. Errors are InputErrors: "FILE:LINE: [table] key: what".
#include "rockshed/input/case.hpp"
#include "rockshed/input/case_schema.hpp"
#include "rockshed/input/dem_case.hpp"
#include "rockshed/input/dem_run.hpp"
#include "rockshed/input/study.hpp"
#include "rockshed/input/toml_reader.hpp"

#include <optional>
#include <string>
#include <string_view>

namespace rockshed::input {

/// A parsed case file whose table and key names the schema accepts.
class CaseDocument {
  public:
    /// Throws InputError: no such file, a syntax error, an unknown table or key.
    static CaseDocument from_file(const std::string& path);
    /// The same from text; `name` stands for the file in messages.
    static CaseDocument from_string(std::string_view text, const std::string& name = "<string>");

    const std::string& file() const { return toml_.file(); }
    /// The case file's folder: relative paths in the case are relative to it.
    std::string directory() const;
    /// The root table, read with the case schema.
    TableReader root() const;
    /// Whether the table at a dotted path ("dem.scene") is in the file.
    bool has_table(std::string_view path) const;
    /// The numbers of one part's tables given as strings with a unit, in file order.
    std::vector<GivenQuantity> given_with_units(CasePart part) const;
    /// The warnings of the plausibility rules (input/plausibility.hpp) on one part's tables.
    std::vector<std::string> plausibility_warnings(CasePart part) const;

  private:
    explicit CaseDocument(TomlDocument toml);
    TomlDocument toml_;
};

/// The parts a command asks for (designated initializers: `{.model = true}`). A part's
/// required tables must be in the file; sweep and uncertainty stay empty when their
/// table is absent. dem_run implies model and dem_cushion; sweep and uncertainty imply
/// model.
struct CaseParts {
    bool model = false;
    bool dem_cushion = false;
    bool dem_run = false;
    bool sweep = false;
    bool uncertainty = false;
};

/// The parts whose tables are in the file ([block]: model; [dem]: DEM cushion; both: the
/// DEM run; [sweep]; [uncertainty]).
CaseParts parts_present(const CaseDocument& doc);

/// What was read of one case file: the parts asked for.
struct CaseFile {
    std::string file;                            ///< path of the case file
    std::string title;                           ///< [case] title ("" if none)
    std::optional<Case> model;                   ///< the analytical model
    std::optional<DemCase> dem_cushion;          ///< the DEM cushion, sized for the block if any
    std::optional<DemRunCase> dem_run;           ///< a DEM run on that cushion
    std::optional<Sweep> sweep;                  ///< [sweep], if in the file and asked for
    std::optional<UncertaintyStudy> uncertainty; ///< [uncertainty], if in the file and asked for

    /// The model with its studies; throws std::logic_error if the model was not read.
    Study study() const;
};

/// Reads the asked parts from one parsed document. Throws InputError.
CaseFile read_case_parts(const CaseDocument& doc, CaseParts parts);
/// Parses the file once and reads the asked parts.
CaseFile read_case_file_parts(const std::string& path, CaseParts parts);
CaseFile read_case_string_parts(std::string_view text, CaseParts parts,
                                const std::string& name = "<string>");

} // namespace rockshed::input
