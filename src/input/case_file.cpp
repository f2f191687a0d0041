// One parse of a case file, checked against the schema, and the parts read from it.
#include "rockshed/input/case_file.hpp"

#include "rockshed/files/file_name.hpp"

#include "rockshed/input/case_schema.hpp"
#include "rockshed/input/plausibility.hpp"

#include <filesystem>

namespace rockshed::input {

CaseDocument::CaseDocument(TomlDocument toml) : toml_(std::move(toml)) {
    if (toml_.root().empty())
        throw InputError(toml_.file(), 0, "file",
                         "the file is empty (or holds only comments): a case file holds at least "
                         "[block], [impact] and [cushion] (examples/paper_5_2_type1.toml)");
    case_schema().check(toml_.root(), toml_.file());
}

CaseDocument CaseDocument::from_file(const std::string& path) {
    if (!std::filesystem::exists(path))
        throw InputError(path, 0, "file", "no such case file");
    return CaseDocument(TomlDocument::from_file(path));
}

CaseDocument CaseDocument::from_string(std::string_view text, const std::string& name) {
    return CaseDocument(TomlDocument::from_string(text, name));
}

std::string CaseDocument::directory() const {
    return std::filesystem::path(file()).parent_path().string();
}

TableReader CaseDocument::root() const {
    return TableReader(toml_.root(), toml_.file(), "", &case_schema());
}

bool CaseDocument::has_table(std::string_view path) const {
    return toml_.root().at_path(path).is_table();
}

std::vector<GivenQuantity> CaseDocument::given_with_units(CasePart part) const {
    return case_schema().given_with_units(toml_.root(), part);
}

std::vector<std::string> CaseDocument::plausibility_warnings(CasePart part) const {
    return input::plausibility_warnings(toml_.root(), part);
}

CaseParts parts_present(const CaseDocument& doc) {
    CaseParts p;
    p.model = doc.has_table("block");
    p.dem_cushion = doc.has_table("dem");
    p.dem_run = p.model && p.dem_cushion;
    p.sweep = doc.has_table("sweep");
    p.uncertainty = doc.has_table("uncertainty");
    return p;
}

CaseFile read_case_parts(const CaseDocument& doc, CaseParts parts) {
    CaseFile f;
    f.file = files::printable(doc.file()); // as reports show it
    f.title = read_case_title(doc);
    if (parts.model || parts.dem_run || parts.dem3d || parts.sweep || parts.uncertainty)
        f.model = read_case(doc);
    if (parts.dem_cushion || parts.dem_run)
        f.dem_cushion = f.model ? read_dem_case(doc, *f.model) : read_dem_case(doc);
    if (parts.dem_run)
        f.dem_run = read_dem_run_case(doc, *f.model, *f.dem_cushion);
    if (parts.dem3d)
        f.dem3d = read_dem3d_case(doc, *f.model);
    if (parts.sweep)
        f.sweep = read_sweep(doc, *f.model);
    if (parts.uncertainty)
        f.uncertainty = read_uncertainty(doc, *f.model);
    return f;
}

CaseFile read_case_file(const std::string& path, CaseParts parts) {
    return read_case_parts(CaseDocument::from_file(path), parts);
}

CaseFile read_case_string(std::string_view text, CaseParts parts, const std::string& name) {
    return read_case_parts(CaseDocument::from_string(text, name), parts);
}

} // namespace rockshed::input
