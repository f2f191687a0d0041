// The cases of a batch: case files and directories of case files, each read with its
// sweep; a file that cannot be read becomes a case carrying the error.
#include "rockshed/input/study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace rockshed::input {

namespace {

studies::BatchCase read_batch_case(const std::string& file) {
    try {
        return batch_case_of(read_study_file(file), file);
    } catch (const std::exception& e) {
        studies::BatchCase c;
        c.name = file;
        c.read_error = e.what();
        return c;
    }
}

} // namespace

studies::BatchCase batch_case_of(const Study& study, const std::string& name) {
    studies::BatchCase c;
    c.name = name;
    c.title = study.base.title;
    c.shape = study.base.shape;
    c.model = study.base.model;
    c.sizing = study.base.sizing;
    c.solver = study.base.solver;
    c.fall_height = study.base.fall_height;
    c.codes = study.base.codes;
    c.sweep = study.sweep;
    c.input_warnings = study.base.warnings;
    return c;
}

std::vector<studies::BatchCase> read_batch_cases(const std::vector<std::string>& inputs) {
    namespace fs = std::filesystem;
    std::vector<studies::BatchCase> cases;
    for (const auto& input : inputs) {
        std::error_code ec;
        if (!fs::is_directory(input, ec)) {
            cases.push_back(read_batch_case(input));
            continue;
        }
        std::vector<std::string> files;
        for (const auto& entry : fs::directory_iterator(input, ec))
            if (entry.is_regular_file() && entry.path().extension() == ".toml")
                files.push_back(entry.path().string());
        if (ec)
            throw std::runtime_error(
                fmt::format("{}: cannot list the directory: {}", input, ec.message()));
        if (files.empty())
            throw std::runtime_error(
                fmt::format("{}: no *.toml case files in the directory", input));
        std::sort(files.begin(), files.end());
        for (const auto& f : files)
            cases.push_back(read_batch_case(f));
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
