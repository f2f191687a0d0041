// The batch: cases and sweep points expanded into rows, run in parallel, in order.
#include "rockshed/core/error.hpp"
#include "rockshed/core/parallel.hpp"
#include "rockshed/io/study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace rockshed::io {

namespace {

void add_case_rows(const std::string& file, std::vector<BatchRow>& rows) {
    BatchRow row;
    row.case_file = file;
    std::shared_ptr<const Study> study;
    try {
        study = std::make_shared<const Study>(read_study_file(file));
    } catch (const std::exception& e) {
        row.error = e.what();
        rows.push_back(std::move(row));
        return;
    }
    row.study = study;
    row.dimension = study->base.model.block.dimension;
    if (!study->sweep) {
        rows.push_back(std::move(row));
        return;
    }
    const auto& axes = study->sweep->axes;
    auto si = [](const SweepAxis& a, double v) {
        return core::ParameterValue{a.parameter,
                                    v * core::study_parameter_entry(a.parameter).si_per_case_unit};
    };
    for (const double a : axes[0].values) {
        if (axes.size() == 1) {
            BatchRow r = row;
            r.varied = {si(axes[0], a)};
            rows.push_back(std::move(r));
            continue;
        }
        for (const double b : axes[1].values) {
            BatchRow r = row;
            r.varied = {si(axes[0], a), si(axes[1], b)};
            rows.push_back(std::move(r));
        }
    }
}

} // namespace

std::vector<BatchRow> plan_batch(const std::vector<std::string>& inputs) {
    namespace fs = std::filesystem;
    std::vector<BatchRow> rows;
    for (const auto& input : inputs) {
        std::error_code ec;
        if (fs::is_directory(input, ec)) {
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
                add_case_rows(f, rows);
        } else {
            add_case_rows(input, rows);
        }
    }
    for (std::size_t i = 0; i < rows.size(); ++i)
        rows[i].index = i + 1;
    return rows;
}

std::vector<BatchRow> slice_rows(std::vector<BatchRow> rows, std::size_t k, std::size_t n) {
    if (n == 0 || k >= n)
        throw std::invalid_argument(
            fmt::format("slice {}/{}: need 0 <= K < N (K is the 0-based slice index)", k, n));
    const std::size_t total = rows.size();
    const std::size_t begin = k * total / n, end = (k + 1) * total / n;
    return {std::make_move_iterator(rows.begin() + static_cast<std::ptrdiff_t>(begin)),
            std::make_move_iterator(rows.begin() + static_cast<std::ptrdiff_t>(end))};
}

void run_batch(std::vector<BatchRow>& rows, unsigned jobs) {
    // Each row writes its own slot and catches its own error: no exception leaves a body.
    core::parallel_for(rows.size(), jobs, [&](std::size_t i) {
        BatchRow& row = rows[i];
        if (!row.study)
            return;
        try {
            core::ShapeParameters shape = row.study->base.shape;
            const core::ImpactModel m =
                core::with_parameters(row.study->base.model, shape, row.varied);
            row.summary = core::simulate_impact(m, row.study->base.solver).summary;
        } catch (const ParameterError& e) {
            row.error = fmt::format("{}: {}", e.key(), e.what());
        } catch (const std::exception& e) {
            row.error = e.what();
        }
    });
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
