// The cases of a batch: case files and directories of case files, each read with its
// sweep; a file that cannot be read becomes a case carrying the error.
#include "rockshed/input/study.hpp"

#include "rockshed/files/file_name.hpp"
#include "rockshed/input/case_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>

namespace rockshed::input {

namespace {

studies::BatchCase read_batch_case(const std::string& file) {
    try {
        return batch_case_of(read_case_file(file, {.sweep = true, .uncertainty = true}), file);
    } catch (const std::exception& e) {
        studies::BatchCase c;
        c.name = files::printable(file);
        c.read_error = files::printable(e.what());
        return c;
    }
}

namespace fs = std::filesystem;

/// Why an entry of a batch folder is not run, "" if it is a case file to run: nothing in
/// a folder is left out silently (each skipped entry is a failed row with this reason).
std::string skip_reason(const fs::directory_entry& entry) {
    std::error_code ec;
    const fs::file_status own = entry.symlink_status(ec);
    const fs::file_status target = entry.status(ec);
    if (fs::is_symlink(own) && !fs::exists(target))
        return "a dangling symbolic link";
    if (fs::is_directory(target))
        return "a folder (batch does not search sub-folders)";
    if (!fs::is_regular_file(target))
        return fs::is_fifo(target)     ? "not a regular file (a FIFO)"
               : fs::is_socket(target) ? "not a regular file (a socket)"
                                       : "not a regular file (a device)";
    if (entry.path().extension() != ".toml")
        return "not a case file (*.toml)";
    if (::access(entry.path().c_str(), R_OK) != 0)
        return std::string("unreadable (") + std::strerror(errno) + ")";
    return "";
}

} // namespace

studies::BatchCase batch_case_of(const CaseFile& study, const std::string& name) {
    if (!study.model)
        throw std::logic_error("batch_case_of: the model part was not read");
    const Case& m = *study.model;
    studies::BatchCase c;
    c.name = files::printable(name); // as reports show it
    c.title = m.title;
    c.shape = m.shape;
    c.model = m.impact_model;
    c.sizing = m.sizing;
    c.solver = m.solver;
    c.fall_height = m.fall_height;
    c.codes = m.codes;
    c.max_dry_density = m.density_measures.max_dry_density;
    c.wave_speed_interval = wave_speed_interval(m);
    c.sweep = study.sweep;
    c.input_warnings = m.warnings;
    return c;
}

std::vector<studies::BatchCase> read_batch_cases(const std::vector<std::string>& inputs) {
    std::vector<studies::BatchCase> cases;
    for (const auto& input : inputs) {
        std::error_code ec;
        if (!fs::is_directory(input, ec)) {
            cases.push_back(read_batch_case(input));
            continue;
        }
        // Every entry, sorted by name: a case file to run, or a row saying why not.
        std::vector<std::pair<std::string, std::string>> entries; // path, skip reason
        for (const auto& entry : fs::directory_iterator(input, ec))
            entries.emplace_back(entry.path().string(), skip_reason(entry));
        if (ec)
            throw std::runtime_error(
                fmt::format("{}: cannot list the directory: {}", input, ec.message()));
        if (std::none_of(entries.begin(), entries.end(),
                         [](const auto& e) { return e.second.empty(); }))
            throw std::runtime_error(
                fmt::format("{}: no *.toml case files in the directory", input));
        std::sort(entries.begin(), entries.end());
        for (const auto& [path, reason] : entries) {
            if (reason.empty()) {
                cases.push_back(read_batch_case(path));
                continue;
            }
            studies::BatchCase skipped;
            skipped.name = files::printable(path);
            skipped.read_error = skipped.name + ": skipped: " + reason;
            cases.push_back(std::move(skipped));
        }
    }
    return cases;
}

std::string study_parameter_si_key(core::StudyParameter p) {
    const auto& e = core::study_parameter_entry(p);
    const std::string_view unit = e.case_unit;
    // The SI unit of the value (the case file's degrees are radians inside).
    const std::string si = unit == "m/s"     ? "m_s"
                           : unit == "kg/m³" ? "kg_m3"
                           : unit == "deg"   ? "rad"
                                             : std::string(unit);
    return fmt::format("{}_{}", e.keyword, si);
}

std::string describe_point(const std::vector<core::ParameterValue>& varied) {
    std::string out;
    for (const auto& pv : varied) {
        const auto& e = core::study_parameter_entry(pv.parameter);
        out += fmt::format("{}{} = {:g} {}", out.empty() ? "" : ", ", e.keyword,
                           pv.value / e.si_per_case_unit, e.case_unit);
    }
    return out;
}

} // namespace rockshed::input
