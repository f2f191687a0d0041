// The cases of a batch: case files and directories of case files, each read with its
// sweep; a file that cannot be read becomes a case carrying the error.
#include "rockshed/io/study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace rockshed::io {

namespace {

studies::BatchCase read_batch_case(const std::string& file) {
    studies::BatchCase c;
    c.name = file;
    try {
        Study study = read_study_file(file);
        c.title = std::move(study.base.title);
        c.shape = std::move(study.base.shape);
        c.model = std::move(study.base.model);
        c.solver = study.base.solver;
        c.sweep = std::move(study.sweep);
        c.input_warnings = std::move(study.base.warnings);
    } catch (const std::exception& e) {
        c.read_error = e.what();
    }
    return c;
}

} // namespace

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

std::string describe_point(const std::vector<core::ParameterValue>& varied) {
    std::string out;
    for (const auto& pv : varied) {
        const auto& e = core::study_parameter_entry(pv.parameter);
        out += fmt::format("{}{} = {:g} {}", out.empty() ? "" : ", ", e.keyword,
                           pv.value / e.si_per_case_unit, e.case_unit);
    }
    return out;
}

} // namespace rockshed::io
