// A LAMMPS run folder's outputs read back into the embedded DEM's samples and summary
// (docs/dem.md "LAMMPS engine").
#include "rockshed/lammps/import.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/dem/guards.hpp"
#include "rockshed/dem/scene_record.hpp"
#include "rockshed/lammps/export.hpp"
#include "run_folder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string_view>
#include <vector>

namespace rockshed::lammps {

namespace {

// A text read line by line, with its name for messages.
class Lines {
  public:
    Lines(const std::string& name, const std::string& text) : name_(name), text_(text) {}
    bool next(std::string_view& line) {
        while (pos_ < text_.size()) {
            const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
            line = std::string_view(text_).substr(pos_, end - pos_);
            pos_ = end + 1;
            ++number_;
            if (!line.empty() && line.front() != '#')
                return true;
        }
        return false;
    }
    [[noreturn]] void fail(const std::string& what) const {
        throw ComputationError(fmt::format("{}:{}: {}", name_, number_, what));
    }
    // The whitespace-separated numbers of a line; a non-finite one is an error.
    std::vector<double> numbers(std::string_view line) const {
        std::vector<double> out;
        std::size_t i = 0;
        while (i < line.size()) {
            while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r'))
                ++i;
            if (i == line.size())
                break;
            std::size_t j = i;
            while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r')
                ++j;
            double v = 0.0;
            const auto r = std::from_chars(line.data() + i, line.data() + j, v);
            if (r.ec != std::errc() || r.ptr != line.data() + j)
                fail("not a number: '" + std::string(line.substr(i, j - i)) + "'");
            if (!std::isfinite(v))
                fail("a non-finite value (" + std::string(line.substr(i, j - i)) +
                     "): the LAMMPS run diverged");
            out.push_back(v);
            i = j;
        }
        return out;
    }

  private:
    std::string name_;
    const std::string& text_;
    std::size_t pos_ = 0;
    int number_ = 0;
};

// One step of steps.txt.
struct StepRow {
    double block = 0.0, base = 0.0, wall = 0.0, x = 0.0, y = 0.0, vy = 0.0, penetration = 0.0,
           energy = 0.0;
};

const std::string& file(const RunOutputs& out, const char* name) {
    const auto it = out.files.find(name);
    if (it == out.files.end())
        throw ComputationError(
            fmt::format("{}/{}: missing: the run folder is incomplete", out.folder, name));
    return it->second;
}

// steps.txt: "step v1 .. v8", steps 0..N in order.
std::vector<StepRow> read_steps(const RunOutputs& out, long long steps) {
    Lines lines(out.folder + "/" + steps_output, file(out, steps_output));
    std::vector<StepRow> rows;
    std::string_view line;
    while (lines.next(line)) {
        const std::vector<double> v = lines.numbers(line);
        if (v.size() != 1 + steps_columns)
            lines.fail(fmt::format("{} values, expected {}", v.size(), 1 + steps_columns));
        if (v[0] != static_cast<double>(rows.size()))
            lines.fail(fmt::format("step {}, expected {}", v[0], rows.size()));
        rows.push_back({v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]});
    }
    if (static_cast<long long>(rows.size()) != steps + 1)
        lines.fail(fmt::format("{} steps, the run was exported with {}: incomplete",
                               rows.size() == 0 ? 0 : rows.size() - 1, steps));
    return rows;
}

// bins.txt: per step "step count" then `count` lines "i Σfy"; returns the downward
// force per bin (−Σfy), row k for step k.
std::vector<std::vector<double>> read_bins(const RunOutputs& out, long long steps,
                                           std::size_t count) {
    Lines lines(out.folder + "/" + bins_output, file(out, bins_output));
    std::vector<std::vector<double>> rows;
    std::string_view line;
    while (lines.next(line)) {
        const std::vector<double> head = lines.numbers(line);
        if (head.size() != 2 || head[0] != static_cast<double>(rows.size()) ||
            head[1] != static_cast<double>(count))
            lines.fail(fmt::format("expected the header 'step {} {}'", rows.size(), count));
        std::vector<double> row(count, 0.0);
        for (std::size_t i = 0; i < count; ++i) {
            if (!lines.next(line))
                lines.fail("the file ends inside a step: incomplete");
            const std::vector<double> v = lines.numbers(line);
            if (v.size() != 2 || v[0] != static_cast<double>(i + 1))
                lines.fail(fmt::format("expected 'bin {} value'", i + 1));
            row[i] = -v[1]; // downward on the base
        }
        rows.push_back(std::move(row));
    }
    if (static_cast<long long>(rows.size()) != steps + 1)
        lines.fail(fmt::format("{} steps, the run was exported with {}: incomplete",
                               rows.size() == 0 ? 0 : rows.size() - 1, steps));
    return rows;
}

// The manifest's lines as key -> value ("key value"; the first line is the version).
std::map<std::string, std::string> manifest_values(const std::string& text) {
    std::map<std::string, std::string> v;
    std::istringstream in(text);
    std::string line;
    std::getline(in, line); // rockshed-lammps-run N
    while (std::getline(in, line)) {
        const std::size_t sp = line.find(' ');
        if (sp != std::string::npos)
            v.emplace(line.substr(0, sp), line.substr(sp + 1));
    }
    return v;
}

// The folder's manifest against the one the inputs export (default settings; the keys
// the export's settings decide are not compared).
void check_manifest(const RunOutputs& out, const dem::SceneParams& p,
                    const core::BlockProfile& envelope, const dem::Packing& packing,
                    const dem::WorldSettings& ws) {
    const std::string name = out.folder + "/" + manifest_file;
    const std::string& text = file(out, manifest_file);
    if (text.rfind("rockshed-lammps-run 1\n", 0) != 0)
        throw ComputationError(name + ":1: not a rockshed LAMMPS run manifest of version 1");
    const ExportedRun expected = export_run(p, envelope, packing, ws);
    for (const RunFile& f : expected.files)
        if (f.name == manifest_file)
            check_run_manifest(out, f.text, {"steps", "end_time", "settle_steps"});
}
// The embedded probe's rule (dem/scene_run.cpp, SceneProbe) over LAMMPS's steps: the
// first step with a contact force on the block starts the sample grid (t = 0 at the step
// before), each sample is the trapezoid mean over output_interval of the step forces and
// the base bins, and the block's state at its end.
class StepSampler {
  public:
    StepSampler(const dem::SceneSetup& setup, int steps_per_sample, double dt, double no_contact)
        : sps_(steps_per_sample), dt_(dt), no_contact_(no_contact), bin_sum_(setup.base_bins, 0.0) {
        record_.base_force.bin_width = setup.base_bin_width;
        record_.base_force.count = setup.base_bins;
    }

    // Step k (>= 1) with the previous step's bins.
    void add(long long k, const StepRow& r, const std::vector<double>& bins,
             const std::vector<double>& prev_bins) {
        dem::StepForces f{static_cast<double>(k) * dt_,
                          std::abs(r.block) > no_contact_ ? r.block : 0.0, r.base, r.wall};
        if (record_.steps.empty()) {
            prev_.base = f.base; // the trapezoid starts from the packing at rest
            prev_.wall = f.wall;
            record_.base_force.static_force = bins;
        }
        const std::vector<double>& before = record_.steps.empty() ? bins : prev_bins;
        if (!contact_ && f.block != 0.0) {
            contact_ = true;
            record_.contact_step = record_.steps.size();
            record_.contact_time = f.time - dt_;
            record_.impact_x = r.x;
            count_ = 0;
            block_ = base_ = wall_ = 0.0;
            std::fill(bin_sum_.begin(), bin_sum_.end(), 0.0);
        }
        block_ += 0.5 * (prev_.block + f.block);
        base_ += 0.5 * (prev_.base + f.base);
        wall_ += 0.5 * (prev_.wall + f.wall);
        for (std::size_t i = 0; i < bin_sum_.size(); ++i)
            bin_sum_[i] += 0.5 * (before[i] + bins[i]);
        record_.impulse += 0.5 * (prev_.block + f.block) * dt_;
        prev_ = f;
        record_.steps.push_back(f);
        if (contact_ && ++count_ == sps_)
            close(f.time, r);
    }
    dem::SceneRecord& record() { return record_; }

  private:
    void close(double time, const StepRow& r) {
        dem::DemSample s;
        s.time = time - record_.contact_time;
        s.impact_force = block_ / sps_;
        s.transmitted_force = base_ / sps_;
        s.wall_vertical_force = wall_ / sps_;
        s.penetration = r.penetration;
        s.velocity = -r.vy; // y up, v downward positive
        for (double& b : bin_sum_) {
            record_.base_force.interval_force.push_back(b / sps_);
            b = 0.0;
        }
        record_.samples.push_back(s);
        count_ = 0;
        block_ = base_ = wall_ = 0.0;
    }

    int sps_;
    double dt_, no_contact_;
    bool contact_ = false;
    int count_ = 0;
    double block_ = 0.0, base_ = 0.0, wall_ = 0.0;
    std::vector<double> bin_sum_;
    dem::StepForces prev_;
    dem::SceneRecord record_;
};

// dem::PhysicsGuard's box and energy limits on the block's states and the free bodies'
// energy, the latter off when the block's prescribed velocity feeds energy in (the
// overlap limit needs the contacts, which LAMMPS does not write).
void guard_steps(const std::vector<StepRow>& rows, const GuardBox& box, bool energy_source,
                 const std::string& name) {
    const double growth = dem::GuardLimits{}.max_energy_growth;
    const double e0 = rows.front().energy;
    for (std::size_t k = 0; k < rows.size(); ++k) {
        const StepRow& r = rows[k];
        if (r.y < box.y_lo - box.margin || r.x < box.x_lo - box.margin ||
            r.x > box.x_hi + box.margin)
            throw ComputationError(fmt::format(
                "{}: step {}: the block left the box (centre at x = {:.4g} m, y = {:.4g} m): "
                "not a physical result (docs/dem.md \"Physics guards\")",
                name, k, r.x, r.y));
        if (!energy_source && e0 > 0.0 && !(r.energy <= growth * e0))
            throw ComputationError(fmt::format(
                "{}: step {}: the energy of the free bodies grew from {:.4g} to {:.4g} J/m "
                "without a source (limit {} x): not a physical result",
                name, k, e0, r.energy, growth));
    }
}

long long manifest_steps(const RunOutputs& out) {
    const std::string& text = file(out, manifest_file);
    const std::size_t at = text.find("\nsteps ");
    long long n = -1;
    if (at != std::string::npos) {
        const char* from = text.data() + at + 7;
        std::from_chars(from, text.data() + text.size(), n);
    }
    if (n < 1)
        throw ComputationError(out.folder + "/" + manifest_file + ": no 'steps N' line");
    return n;
}

} // namespace

std::vector<std::string> manifest_differences(const std::string& folder_manifest,
                                              const std::string& case_manifest,
                                              const std::vector<std::string>& ignore) {
    const std::map<std::string, std::string> a = manifest_values(folder_manifest);
    std::map<std::string, std::string> b = manifest_values(case_manifest);
    for (const auto& [key, value] : a)
        b.emplace(key, "none"); // keys of the folder only
    std::vector<std::string> out;
    for (const auto& [key, value] : b) {
        if (std::find(ignore.begin(), ignore.end(), key) != ignore.end())
            continue;
        const auto it = a.find(key);
        const std::string mine = it == a.end() ? "none" : it->second;
        if (mine != value)
            out.push_back(fmt::format("{} {} (the case: {})", key, mine, value));
    }
    return out;
}

void check_run_manifest(const RunOutputs& out, const std::string& case_manifest,
                        const std::vector<std::string>& ignore) {
    const std::vector<std::string> d =
        manifest_differences(file(out, manifest_file), case_manifest, ignore);
    if (d.empty())
        return;
    std::string list;
    bool older = false; // keys the folder lacks: written before the manifest had them
    for (const std::string& x : d) {
        list += (list.empty() ? "" : "; ") + x;
        older = older || x.find(" none (the case: ") != std::string::npos;
    }
    throw ComputationError(out.folder + "/" + manifest_file +
                           ": the folder was exported from another case or scene: " + list +
                           (older ? " (keys it lacks: an export of an older rockshed)" : "") +
                           " (export it again from this case)");
}

std::string lammps_error_line(const std::string& text) {
    std::size_t at = text.rfind("ERROR", 0) == 0 ? 0 : text.find("\nERROR");
    if (at == std::string::npos)
        return "";
    if (text[at] == '\n')
        ++at;
    return text.substr(at, text.find('\n', at) - at);
}

dem::DemRunResult import_run(const RunOutputs& out, const dem::SceneParams& p,
                             const core::BlockProfile& envelope, const dem::Packing& packing,
                             const dem::WorldSettings& ws) {
    const dem::SceneSetup setup = dem::setup_scene(p, envelope, packing, ws);
    check_manifest(out, p, envelope, packing, ws);
    if (file(out, done_output).find("rockshed: run complete") == std::string::npos)
        throw ComputationError(out.folder + "/" + done_output +
                               ": LAMMPS did not complete the run");
    const long long n = manifest_steps(out);
    const std::vector<StepRow> rows = read_steps(out, n);
    const std::vector<std::vector<double>> bins = read_bins(out, n, setup.base_bins);
    guard_steps(rows, guard_box(packing, setup.block), p.mode == dem::LoadingMode::ConstantVelocity,
                out.folder + "/" + steps_output);
    const double M = setup.info.block.mass;
    StepSampler sampler(setup, setup.info.steps_per_sample, ws.time_step,
                        contact_force_tolerance * M * std::hypot(ws.gravity_x, ws.gravity_y));
    for (long long k = 1; k <= n; ++k)
        sampler.add(k, rows[k], bins[k], bins[k - 1]);
    dem::SceneRecord& rec = sampler.record();
    if (rec.samples.empty())
        throw ComputationError(out.folder + "/" + steps_output +
                               ": the block never touched the cushion within the run");
    // The stop rule of run_scene on the samples; what follows is dropped.
    const dem::SceneStop stop =
        dem::find_scene_end(rec.samples, rec.contact_time, p, setup.end_penetration);
    rec.samples.resize(stop.samples);
    rec.base_force.interval_force.resize(stop.samples * setup.base_bins);
    const std::size_t last = rec.contact_step + stop.samples * setup.info.steps_per_sample;
    rec.steps.resize(last);
    const StepRow& end_row = rows[last];
    dem::RecordEnd end;
    end.block_mass = M;
    end.end_velocity = -end_row.vy;
    end.end_time = static_cast<double>(last) * ws.time_step;
    end.reason = stop.stopped ? stop.reason : "the end of the LAMMPS run";
    end.capped = !stop.stopped || stop.max_duration;
    end.cap = stop.stopped ? fmt::format("max_duration = {} s", p.max_duration)
                           : fmt::format("the exported end t = {} s", end.end_time);
    rec.impulse = 0.0; // over the kept steps only
    for (std::size_t k = 0; k < rec.steps.size(); ++k)
        rec.impulse +=
            0.5 * ((k ? rec.steps[k - 1].block : 0.0) + rec.steps[k].block) * ws.time_step;
    dem::DemRunResult res;
    res.scene = setup.info;
    res.summary.warnings = setup.warnings;
    dem::summarize_scene(res, std::move(rec), p, envelope, packing, ws, end);
    res.summary.steps = static_cast<long long>(last);
    if (const auto log = out.files.find(log_output); log != out.files.end()) {
        const std::size_t at = log->second.rfind("Loop time of ");
        if (at != std::string::npos)
            res.summary.runtime_s = std::atof(log->second.c_str() + at + 13);
    }
    res.summary.notes.push_back(
        "engine: LAMMPS (docs/dem.md \"LAMMPS engine\"); the overlap statistics and the "
        "Fig. 7 cell stress are not measured by it (0)");
    return res;
}

} // namespace rockshed::lammps
