// The 3D run's output files (README.txt of the run folder, docs/lammps-3d.md "Output
// files") parsed into samples, and the read-outs of the seed paper Sects. 2.3–2.4.
#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/dem/scene_samples.hpp"
#include "rockshed/lammps/scene3d.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <string_view>

namespace rockshed::lammps {

namespace {

/// The text's lines with their 1-based numbers; '#' comment lines and blank lines left out.
struct Line {
    std::size_t number = 0;
    std::vector<std::string_view> fields;
};

std::vector<Line> data_lines(const OutputText& file) {
    std::vector<Line> out;
    std::string_view text = file.text;
    std::size_t number = 0;
    while (!text.empty()) {
        const std::size_t end = text.find('\n');
        std::string_view line = text.substr(0, end);
        text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
        ++number;
        Line l{number, {}};
        std::size_t i = 0;
        while (i < line.size()) {
            while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r'))
                ++i;
            std::size_t j = i;
            while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r')
                ++j;
            if (j > i)
                l.fields.push_back(line.substr(i, j - i));
            i = j;
        }
        if (!l.fields.empty() && l.fields[0].front() != '#')
            out.push_back(std::move(l));
    }
    return out;
}

[[noreturn]] void fail(const OutputText& file, std::size_t line, const std::string& what) {
    throw ComputationError(fmt::format("{}:{}: {}", file.name, line, what));
}

double number(const OutputText& file, const Line& l, std::size_t field, const char* what) {
    if (field >= l.fields.size())
        fail(file, l.number,
             fmt::format("{} fields, expected {} ({} missing): the run may have been cut off",
                         l.fields.size(), field + 1, what));
    const std::string_view f = l.fields[field];
    double x = 0.0;
    const auto r = std::from_chars(f.data(), f.data() + f.size(), x);
    if (r.ec != std::errc{} || r.ptr != f.data() + f.size())
        fail(file, l.number, fmt::format("{} '{}' is not a number", what, f));
    if (!std::isfinite(x))
        fail(file, l.number, fmt::format("{} is {}: the run became unstable (no result)", what, f));
    return x;
}

void require_fields(const OutputText& file, const Line& l, std::size_t n) {
    if (l.fields.size() != n)
        fail(file, l.number, fmt::format("{} fields, expected {}", l.fields.size(), n));
}

long long step_of(const OutputText& file, const Line& l) {
    const double s = number(file, l, 0, "step");
    if (s < 0.0 || s != std::floor(s))
        fail(file, l.number, fmt::format("step {} is not a step number", s));
    return static_cast<long long>(s);
}

/// rings.txt: blocks of "step rows" then `rows` lines "ring F_N count".
std::map<long long, std::vector<Line>> ring_blocks(const OutputText& file, int rings) {
    std::map<long long, std::vector<Line>> out;
    const std::vector<Line> lines = data_lines(file);
    for (std::size_t i = 0; i < lines.size();) {
        require_fields(file, lines[i], 2);
        const long long step = step_of(file, lines[i]);
        if (number(file, lines[i], 1, "rows") != rings)
            fail(file, lines[i].number,
                 fmt::format("{} rows, the definition has {} rings", lines[i].fields[1], rings));
        if (i + static_cast<std::size_t>(rings) >= lines.size())
            fail(file, lines[i].number,
                 fmt::format("the block of step {} ends before its {} rows: the run "
                             "was cut off",
                             step, rings));
        std::vector<Line> rows(lines.begin() + static_cast<long>(i) + 1,
                               lines.begin() + static_cast<long>(i) + 1 + rings);
        for (int r = 0; r < rings; ++r) {
            require_fields(file, rows[r], 3);
            if (number(file, rows[r], 0, "ring") != r + 1)
                fail(file, rows[r].number,
                     fmt::format("ring {} where ring {} was expected", rows[r].fields[0], r + 1));
        }
        out[step] = std::move(rows);
        i += 1 + static_cast<std::size_t>(rings);
    }
    return out;
}

SettleReport parse_settle(const OutputText& file) {
    const std::vector<Line> lines = data_lines(file);
    if (lines.empty() || lines[0].fields[0] != "rockshed-lammps3d-settle")
        fail(file, lines.empty() ? 1 : lines[0].number, "not a rockshed 3D settle report");
    if (lines.back().fields[0] != "end")
        fail(file, lines.back().number, "no 'end' line: the pour was cut off");
    SettleReport s;
    std::map<std::string_view, double*> keys{{"sand_mass_kg", &s.sand_mass},
                                             {"base_force_N", &s.base_force},
                                             {"wall_force_N", &s.wall_force},
                                             {"max_speed_m_s", &s.max_speed},
                                             {"surface_height_m", &s.surface_height},
                                             {"window_dry_density_kg_m3", &s.window_dry_density},
                                             {"window_void_ratio", &s.window_void_ratio}};
    double spheres = -1.0;
    for (std::size_t i = 1; i + 1 < lines.size(); ++i) {
        require_fields(file, lines[i], 2);
        const std::string_view key = lines[i].fields[0];
        if (key == "sand_spheres")
            spheres = number(file, lines[i], 1, "sand_spheres");
        else if (key == "kinetic_energy_J") // optional: older folders lack it
            s.kinetic_energy = number(file, lines[i], 1, "kinetic_energy_J");
        else if (auto k = keys.find(key); k != keys.end()) {
            *k->second = number(file, lines[i], 1, k->first.data());
            keys.erase(k);
        } else
            fail(file, lines[i].number, fmt::format("unknown key '{}'", key));
    }
    if (spheres < 0.0 || !keys.empty())
        fail(file, lines.back().number,
             fmt::format("missing key {}", spheres < 0.0 ? "sand_spheres" : keys.begin()->first));
    s.sand_spheres = static_cast<std::size_t>(spheres);
    return s;
}

std::vector<StepForce> parse_steps(const OutputText& file, std::size_t expected) {
    std::vector<StepForce> out;
    for (const Line& l : data_lines(file)) {
        require_fields(file, l, 5);
        StepForce s{number(file, l, 1, "time_s"), number(file, l, 2, "F_block_N"),
                    number(file, l, 3, "F_base_N"), number(file, l, 4, "z_low_m")};
        out.push_back(s);
    }
    if (out.size() < expected)
        fail(file, data_lines(file).empty() ? 1 : data_lines(file).back().number,
             fmt::format("{} steps, the run has {}: it was cut off", out.size(), expected));
    return out;
}

void check_complete(const OutputText& file, long long steps) {
    const std::vector<Line> lines = data_lines(file);
    if (lines.size() != 1 || lines[0].fields.size() != 2 ||
        lines[0].fields[0] != "rockshed-lammps3d-complete" ||
        number(file, lines[0], 1, "steps") != static_cast<double>(steps))
        fail(file, lines.empty() ? 1 : lines[0].number,
             fmt::format("expected 'rockshed-lammps3d-complete {}': the impact run did not finish",
                         steps));
}

/// The block's axis (x, y) from the box's centre [m], against the lateral limit [m].
void check_lateral(const OutputText& file, const Line& l, long long step,
                   std::pair<double, double> offset, double limit, Scene3dRun& run) {
    const double off = std::max(std::abs(offset.first), std::abs(offset.second));
    run.max_lateral_offset = std::max(run.max_lateral_offset, off);
    if (off > limit)
        fail(file, l.number,
             fmt::format("step {}: the block's axis is {:.4g} m from the box's centre in x and "
                         "{:.4g} m in y, past the lateral limit {:.4g} m (its rim at the box's "
                         "side): the block left the cushion sideways; no result",
                         step, offset.first, offset.second, limit));
}

/// guards.txt: every sample's smallest contact distance and energy, checked against the
/// limits as they come (the first line past one is the error).
void parse_guards(const OutputText& file, const Scene3dDefinition& def,
                  const Scene3dGuardLimits& lim, Scene3dRun& run) {
    const std::vector<Line> lines = data_lines(file);
    if (lines.empty())
        fail(file, 1, "no guard lines: the impact run was cut off");
    run.min_contact_distance = run.min_grain_distance = 1e300;
    // Two spheres in contact (any, or two grains) closer than (1 − ratio) × the smallest
    // diameter they can have.
    const auto check_overlap = [&](const Line& l, long long step, double dist, double d,
                                   const char* which) {
        if (dist < (1.0 - lim.overlap_diameter_ratio) * d)
            fail(file, l.number,
                 fmt::format("step {}: two {} in contact have their centres {:.4g} m apart, "
                             "below (1 - {}) x the smallest diameter {:.4g} m: an overlap past "
                             "{:.0f} % of a diameter, which the linear contact does not model "
                             "(raise k_n: wave_speed, or lower v0); no result",
                             step, which, dist, lim.overlap_diameter_ratio, d,
                             100.0 * lim.overlap_diameter_ratio));
    };
    // Five columns: a folder of an older rockshed, without the block's axis.
    run.lateral_measured = lines.front().fields.size() == 7;
    const double xc = 0.5 * def.cushion_width, lateral = lateral_escape_limit(def, lim);
    for (const Line& l : lines) {
        require_fields(file, l, run.lateral_measured ? 7 : 5);
        const long long step = step_of(file, l);
        const double dist = number(file, l, 2, "min_contact_distance_m");
        const double grains = number(file, l, 3, "min_grain_distance_m");
        const double e = number(file, l, 4, "energy_J");
        if (&l == &lines.front())
            run.start_energy = e;
        run.max_energy = std::max(run.max_energy, e);
        run.min_contact_distance = std::min(run.min_contact_distance, dist);
        run.min_grain_distance = std::min(run.min_grain_distance, grains);
        check_overlap(l, step, dist, smallest_sphere_diameter(def), "spheres");
        check_overlap(l, step, grains, def.d_min, "grains");
        if (e > lim.energy_growth * run.start_energy && run.start_energy > 0.0)
            fail(file, l.number,
                 fmt::format("step {}: the energy of the moving bodies grew from {:.6g} to {:.6g} "
                             "J, past {} x its start: the run is unstable (time step, stiffness); "
                             "no result",
                             step, run.start_energy, e, lim.energy_growth));
        if (run.lateral_measured)
            check_lateral(
                file, l, step,
                {number(file, l, 5, "block_x_m") - xc, number(file, l, 6, "block_y_m") - xc},
                lateral, run);
    }
    run.guards_measured = true;
}

/// The block through the base: its lowest point escape_diameters d_max below the base
/// spheres' centres.
void check_escape(const OutputText& file, const Scene3dDefinition& def,
                  const Scene3dGuardLimits& lim, double z_low, std::size_t line) {
    const double floor = -0.5 * derive(def).base_spacing - lim.escape_diameters * def.d_max;
    if (z_low < floor)
        fail(file, line,
             fmt::format("the block's lowest point is at z = {:.4g} m, below the base (its "
                         "spheres' centres less {} d_max = {:.4g} m): the block left the box "
                         "through the base; no result",
                         z_low, lim.escape_diameters, floor));
}

} // namespace

double settle_energy_ratio(const SettleReport& s, const Scene3dDefinition& def) {
    const double potential = s.sand_mass * units::standard_gravity * 0.5 * def.thickness;
    return s.kinetic_energy < 0.0 || potential <= 0.0 ? -1.0 : s.kinetic_energy / potential;
}

std::vector<std::string> settle_warnings(const SettleReport& s, const Scene3dDefinition& def) {
    std::vector<std::string> w;
    const double ratio = settle_energy_ratio(s, def);
    if (ratio > settle_rest_energy_ratio)
        w.push_back(fmt::format(
            "the cushion is not at rest after settle_time = {} s: its grains' kinetic energy is "
            "{:.3g} J, {:.3g} of their potential energy m g T/2 (at rest: below {:.0e}); a "
            "longer settle_time settles it",
            def.settle_time, s.kinetic_energy, ratio, settle_rest_energy_ratio));
    if (std::abs(s.window_void_ratio - def.target_void_ratio) > void_ratio_tolerance_3d)
        w.push_back(fmt::format(
            "the settled void ratio e = {:.3f} (interior window) is {:.3f} from the target {} "
            "(tolerance {}): {} (docs/lammps-3d.md \"Void ratio\")",
            s.window_void_ratio, s.window_void_ratio - def.target_void_ratio, def.target_void_ratio,
            void_ratio_tolerance_3d,
            def.deposition == Deposition::Aimed
                ? "the aimed pour's levers come from a curve measured on one grading (D/d_max "
                  "12); another seed or grading can miss it"
                : "deposition = \"free\" pours with deposition_friction and "
                  "deposition_rolling_friction as given; \"aimed\" aims at the target"));
    return w;
}

double lateral_escape_limit(const Scene3dDefinition& def, const Scene3dGuardLimits& limits) {
    // The rim, D/2 from the axis, reaches the side at W/2 from the centre: (W − D)/2.
    return limits.lateral_fraction * 0.5 *
           (def.cushion_width - 2.0 * def.block.profile.max_radius());
}

double smallest_sphere_diameter(const Scene3dDefinition& def) {
    return std::min({def.d_min, derive(def).base_spacing, def.block.sphere_diameter});
}

SettleReport parse_settle_report(const OutputText& file) {
    return parse_settle(file);
}

Scene3dRun parse_run_output(const RunOutputTexts& t, const Scene3dDefinition& def,
                            const Scene3dGuardLimits& limits) {
    const Scene3dDerived dv = derive(def);
    check_complete(t.complete, dv.impact_steps);
    Scene3dRun run;
    run.settle = parse_settle(t.settle);
    run.steps = parse_steps(t.steps, static_cast<std::size_t>(dv.impact_steps) + 1);
    const std::map<long long, std::vector<Line>> rings = ring_blocks(t.rings, def.rings);
    for (const Line& l : data_lines(t.samples)) {
        require_fields(t.samples, l, 7);
        const long long step = step_of(t.samples, l);
        if (step == 0)
            continue; // fix print's line at the start: no interval yet
        const long long want = static_cast<long long>(run.samples.size() + 1) * dv.steps_per_sample;
        if (step != want)
            fail(t.samples, l.number,
                 fmt::format("step {} where step {} was expected", step, want));
        Scene3dSample s;
        s.time = number(t.samples, l, 1, "time_s");
        s.block_force = number(t.samples, l, 2, "F_block_N");
        s.base_force = number(t.samples, l, 3, "F_base_N");
        s.wall_force = number(t.samples, l, 4, "F_walls_N");
        s.block_bottom = number(t.samples, l, 5, "z_low_m");
        s.block_velocity = number(t.samples, l, 6, "v_down_m_s");
        check_escape(t.samples, def, limits, s.block_bottom, l.number);
        const auto block = rings.find(step);
        if (block == rings.end())
            fail(t.rings, 1,
                 fmt::format("no rings for step {} (samples.txt line {})", step, l.number));
        for (const Line& r : block->second)
            s.ring_force.push_back(number(t.rings, r, 1, "F_N"));
        if (run.ring_spheres.empty())
            for (const Line& r : block->second)
                run.ring_spheres.push_back(
                    static_cast<std::size_t>(number(t.rings, r, 2, "count")));
        run.samples.push_back(std::move(s));
    }
    if (run.samples.size() != dv.samples)
        fail(t.samples, data_lines(t.samples).empty() ? 1 : data_lines(t.samples).back().number,
             fmt::format("{} samples, the run has {}: it was cut off", run.samples.size(),
                         dv.samples));
    if (!t.guards.name.empty())
        parse_guards(t.guards, def, limits, run);
    return run;
}

// --- read-outs -----------------------------------------------------------------------

namespace {

/// Largest value and the time of its sample.
std::pair<double, double> peak(const std::vector<double>& v, const std::vector<Scene3dSample>& s) {
    const auto it = std::max_element(v.begin(), v.end());
    return {*it, s[static_cast<std::size_t>(it - v.begin())].time};
}

/// The radius within which `share` of the ring forces act, linear within each ring.
double spread_radius(const std::vector<double>& ring, double width, double share) {
    double total = 0.0;
    for (double f : ring)
        total += f;
    double sum = 0.0;
    for (std::size_t i = 0; i < ring.size(); ++i) {
        if (ring[i] > 0.0 && sum + ring[i] >= share * total)
            return width * (static_cast<double>(i) + (share * total - sum) / ring[i]);
        sum += ring[i];
    }
    return width * static_cast<double>(ring.size());
}

/// The load spread at the sample of the peak base force (moving average of the rings
/// as of F_t), over the first sample's rings.
void read_spread(const Scene3dRun& run, const Scene3dDefinition& def, std::size_t peak, int h,
                 Scene3dReadout& r) {
    if (r.contact_time <= run.samples.front().time)
        return; // no static sample
    const std::size_t n = run.samples.size(),
                      lo = peak >= static_cast<std::size_t>(h) ? peak - h : 0;
    const std::size_t hi = std::min(n - 1, peak + static_cast<std::size_t>(h));
    std::vector<double> dyn(run.samples.front().ring_force.size(), 0.0);
    for (std::size_t i = 0; i < dyn.size(); ++i) {
        for (std::size_t j = lo; j <= hi; ++j)
            dyn[i] += run.samples[j].ring_force[i];
        dyn[i] = dyn[i] / static_cast<double>(hi - lo + 1) - run.samples.front().ring_force[i];
    }
    double total = 0.0;
    for (double f : dyn)
        total += f;
    if (!(total > 0.0))
        return;
    const double width = derive(def).ring_width;
    r.load_spread_found = true;
    r.load_spread_radius_50 = spread_radius(dyn, width, 0.5);
    r.load_spread_radius_90 = spread_radius(dyn, width, 0.9);
    r.peak_ring_force = dyn;
    for (std::size_t i = 0; i < dyn.size(); ++i) {
        const double a = ring_area_in_square(width * static_cast<double>(i),
                                             width * static_cast<double>(i + 1), def.cushion_width);
        r.peak_ring_pressure.push_back(a > 0.0 ? dyn[i] / a : 0.0);
    }
}

/// The second wave on the block (the 2D rule, dem::read_second_wave on the moving
/// average with times from the contact) and the rebound after the deepest sample.
void read_second_wave_and_rebound(const Scene3dRun& run, const std::vector<double>& ff_avg,
                                  Scene3dReadout& r) {
    std::vector<dem::DemSample> s(run.samples.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
        s[i].time = run.samples[i].time - r.contact_time;
        s[i].impact_force_avg = ff_avg[i];
    }
    const dem::FirstWaveReadout first =
        dem::read_first_wave(s, r.peak_block_force, r.time_to_peak_block);
    const dem::SecondWaveReadout second = dem::read_second_wave(s, first, r.peak_block_force);
    r.second_wave_found = second.found;
    r.second_wave_time = second.time;
    r.second_wave_peak_force = second.peak_force;
    const dem::FirstWavePeak first_peak = dem::read_first_wave_peak(s, r.peak_block_force);
    r.first_wave_peak_block_force = first_peak.peak_force;
    r.first_wave_time_to_peak = first_peak.time_to_peak;
    std::size_t deepest = 0;
    for (std::size_t i = 0; i < run.samples.size(); ++i)
        if (run.samples[i].block_bottom < run.samples[deepest].block_bottom)
            deepest = i;
    for (std::size_t i = deepest; i < run.samples.size(); ++i)
        r.rebound_velocity = std::max(r.rebound_velocity, -run.samples[i].block_velocity);
}

} // namespace

/// The paper's moving average (Sect. 2.3): the mean of the 2h + 1 interval means around
/// each sample, truncated at the ends (as dem::centred_moving_average).
std::vector<double> scene3d_moving_average(const std::vector<double>& x, int h) {
    std::vector<double> out(x.size(), 0.0);
    const long n = static_cast<long>(x.size());
    for (long i = 0; i < n; ++i) {
        const long lo = std::max(0L, i - h), hi = std::min(n - 1, i + h);
        double sum = 0.0;
        for (long j = lo; j <= hi; ++j)
            sum += x[static_cast<std::size_t>(j)];
        out[static_cast<std::size_t>(i)] = sum / static_cast<double>(hi - lo + 1);
    }
    return out;
}

Scene3dReadout read_run(const Scene3dRun& run, const Scene3dDefinition& def) {
    if (run.samples.empty() || run.steps.empty())
        throw ComputationError("a 3D run without samples or steps");
    Scene3dReadout r;
    // First contact: F_f above 1e-6 M g (before it, F_f = Σ f_z + M g is round-off).
    const double touch = 1.0e-6 * def.block.mass * rockshed::units::standard_gravity;
    const auto contact =
        std::find_if(run.steps.begin(), run.steps.end(),
                     [touch](const StepForce& s) { return s.block_force > touch; });
    if (contact == run.steps.end())
        throw ComputationError("the block never touched the cushion in the run");
    r.contact_time = contact->time;
    r.static_base_force = run.steps.front().base_force;
    // Sect. 2.3: 0.5 ms samples averaged over 1 ms (h = 1 interval on either side).
    const int h = static_cast<int>(std::lround(0.5e-3 / def.output_interval));
    std::vector<double> ff, ft;
    double lowest = contact->z_low;
    for (const Scene3dSample& s : run.samples) {
        ff.push_back(s.block_force);
        ft.push_back(s.base_force);
        lowest = std::min(lowest, s.block_bottom);
    }
    const std::vector<double> ff_avg = scene3d_moving_average(ff, h);
    const auto [pf, tf] = peak(ff_avg, run.samples);
    const std::vector<double> ft_avg = scene3d_moving_average(ft, h);
    const auto [pt, tt] = peak(ft_avg, run.samples);
    r.peak_block_force = pf;
    r.time_to_peak_block = tf - r.contact_time;
    r.peak_base_force = pt;
    r.time_to_peak_base = tt - r.contact_time;
    // Sect. 2.4: t_p from the first contact to F_t = static + 1 kN, linear between steps.
    const double level = r.static_base_force + 1.0e3;
    for (auto it = contact; it != run.steps.end(); ++it) {
        if (it->base_force < level)
            continue;
        const StepForce& b = *(it == run.steps.begin() ? it : it - 1);
        const double u = it->base_force > b.base_force
                             ? (level - b.base_force) / (it->base_force - b.base_force)
                             : 1.0;
        r.arrival_found = true;
        r.arrival_time = b.time + std::clamp(u, 0.0, 1.0) * (it->time - b.time) - r.contact_time;
        r.arrival_wave_speed = r.arrival_time > 0.0 ? def.thickness / r.arrival_time : 0.0;
        break;
    }
    for (const StepForce& s : run.steps)
        lowest = std::min(lowest, s.z_low);
    r.max_penetration = contact->z_low - lowest;
    r.final_velocity = run.samples.back().block_velocity;
    r.peak_base_force_over_static = r.peak_base_force - r.static_base_force;
    r.ring_width = derive(def).ring_width;
    read_second_wave_and_rebound(run, ff_avg, r);
    read_spread(
        run, def,
        static_cast<std::size_t>(std::max_element(ft_avg.begin(), ft_avg.end()) - ft_avg.begin()),
        h, r);
    return r;
}

} // namespace rockshed::lammps
