#pragma once
// One way to read a case file. The file is parsed once into a CaseDocument, which checks
// every table and key name against the case schema (input/case_schema.hpp): unknown
// tables and keys are errors whichever command reads the file. A command asks for the
// parts it needs (CaseParts) and gets them in one CaseFile (read_case_file,
// read_case_string); the readers of the parts compose on that document and read only
// their own tables:
//
//   part          tables                                         reader (header)
//   model         [block] [impact] [cushion] [solver] [codes]    read_case (case.hpp)
//   dem_cushion   [dem] [dem.particles] [dem.contact] [dem.packing]
//                                                                read_dem_case (dem_case.hpp)
//   dem_run       model, dem_cushion, [dem.scene] [dem.calibration]
//                                                                read_dem_run_case (dem_run.hpp)
//   dem3d         model, [dem.scene3d]                           read_dem3d_case (dem3d_case.hpp)
//   sweep         [sweep] [sweep.second]                         read_sweep (study.hpp)
//   uncertainty   [uncertainty] [uncertainty.NAME]               read_uncertainty (study.hpp)
//
// [case] goes with every part. Errors are InputErrors: "FILE:LINE: [table] key: what"; a
// required table that is missing: "FILE: [table]: missing (required table)".
#include "rockshed/input/case.hpp"
#include "rockshed/input/case_schema.hpp"
#include "rockshed/input/dem3d_case.hpp"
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
/// table is absent. dem_run implies model and dem_cushion; dem3d, sweep and uncertainty
/// imply model.
struct CaseParts {
    bool model = false;
    bool dem_cushion = false;
    bool dem_run = false;
    bool dem3d = false;
    bool sweep = false;
    bool uncertainty = false;
};

/// The parts whose tables are in the file ([block]: model; [dem]: DEM cushion; both: the
/// DEM run; [sweep]; [uncertainty]). dem3d is never set: whether a block is 3D is a value
/// of [block], not a table (is_3d_case on the model).
CaseParts parts_present(const CaseDocument& doc);

/// What was read of one case file: the parts asked for (and those they imply), each
/// read once. The model with its sweep and uncertainty is what the studies run
/// (batch_case_of, the Monte Carlo report); dem_run and dem3d hold their own copy of the
/// model, the run's inputs as one value.
struct CaseFile {
    std::string file;                            ///< path of the case file, as reports show it
    std::string title;                           ///< [case] title ("" if none)
    std::optional<Case> model;                   ///< the analytical model
    std::optional<DemCase> dem_cushion;          ///< the DEM cushion, sized for the block if any
    std::optional<DemRunCase> dem_run;           ///< a 2D DEM run on that cushion
    std::optional<Dem3dCase> dem3d;              ///< the 3D scene run by LAMMPS
    std::optional<Sweep> sweep;                  ///< [sweep], if in the file and asked for
    std::optional<UncertaintyStudy> uncertainty; ///< [uncertainty], if in the file and asked for
};

/// Parses the file once and reads the asked parts. Throws InputError naming file, line
/// and key (a missing file: "PATH: file: no such case file").
CaseFile read_case_file(const std::string& path, CaseParts parts);
/// The same from text (tests and the fuzzer feed TOML inline); `name` stands for the file
/// in messages and is the folder relative paths in the case start from.
CaseFile read_case_string(std::string_view text, CaseParts parts,
                          const std::string& name = "<string>");
/// Reads the asked parts from one parsed document (the two above, and a caller that
/// reads several part sets of one parse, like the fuzzer).
CaseFile read_case_parts(const CaseDocument& doc, CaseParts parts);

} // namespace rockshed::input
