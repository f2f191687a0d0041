// The 3D thickness study with LAMMPS: the scene table, the model's Π of every scene, the
// cushions shared between scenes, the read-outs of a run and the scene table's row
// (docs/slab3d/README.md).
#include "rockshed/lammps/slab3d_study.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/core/hash.hpp"
#include "rockshed/core/units.hpp"
#include "rockshed/dem/scene_samples.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace rockshed::lammps {

namespace u = rockshed::units;

const char* slab3d_shape_keyword(Slab3dShape shape) {
    return shape == Slab3dShape::Flat ? "flat" : "cap";
}

namespace {

std::string number_text(double x) {
    return fmt::format("{:g}", x) + (x == std::floor(x) ? ".0" : "");
}

// The table's rows in the order they are written; ids from the parameters.
class Scene3dTable {
  public:
    /// v0 from H (√(2 g H)) when drop_height > 0, else `velocity`.
    void add(const char* group, Slab3dShape shape, double D, double M, double velocity,
             double drop_height, double T, std::uint32_t seed = 1) {
        const double v0 = drop_height > 0.0
                              ? std::sqrt(2.0 * u::standard_gravity * drop_height) // v0 = √(2 g H)
                              : velocity;
        const std::string speed =
            drop_height > 0.0 ? fmt::format("H{:g}", drop_height) : fmt::format("v{:g}", velocity);
        const std::string id = fmt::format("{}_D{}_M{:g}t_{}_T{}_s{}", slab3d_shape_keyword(shape),
                                           number_text(D), M / 1000.0, speed, number_text(T), seed);
        scenes_.push_back({id, group, shape, D, M, v0, drop_height, T, seed});
    }
    std::vector<Slab3dScene> take() { return std::move(scenes_); }

  private:
    std::vector<Slab3dScene> scenes_;
};

} // namespace

Slab3dScene slab3d_central_scene() {
    // The CERI 5 t weight (observations: F_t/F_f 1.1–1.2 at 70 cm): cap, D = 1.25 m (as
    // docs/slab-load.md's plausibility table assumes), from H = 20 m on T = 0.7 m.
    Scene3dTable t;
    t.add("full scale 5 t", Slab3dShape::Cap, 1.25, 5000.0, 0.0, 20.0, 0.7);
    return t.take().front();
}

std::vector<Slab3dScene> slab3d_study_scenes() {
    using Shape = Slab3dShape;
    Scene3dTable t;
    // The thickness sweep: the 2 t block of docs/lammps-3d.md (D = 1 m) from H = 20 m,
    // flat and cap, on every T.
    for (const double T : {0.5, 0.7, 0.9, 1.2, 1.5})
        for (const Shape s : {Shape::Flat, Shape::Cap})
            t.add("T sweep 2 t", s, 1.0, 2000.0, 0.0, 20.0, T);
    // The full-scale set-ups (docs/slab3d/README.md for what the sources leave out): 2 t
    // and 3 t weights (D = 1 m) on 0.9 m from H = 10, 20, 30 m (the 2 t from 20 m is the
    // sweep's); the 5 t weight (D = 1.25 m) on 0.5, 0.7 and 0.9 m; all with the cap.
    for (const double H : {10.0, 30.0})
        t.add("full scale 2 t", Shape::Cap, 1.0, 2000.0, 0.0, H, 0.9);
    for (const double H : {10.0, 20.0, 30.0})
        t.add("full scale 3 t", Shape::Cap, 1.0, 3000.0, 0.0, H, 0.9);
    for (const double T : {0.5, 0.7, 0.9})
        for (const double H : {10.0, 20.0, 30.0})
            t.add("full scale 5 t", Shape::Cap, 1.25, 5000.0, 0.0, H, T);
    // The seeds: the 5 t weight on 0.7 m, all three heights, on two more packings.
    for (std::uint32_t seed = 2; seed <= 3; ++seed)
        for (const double H : {10.0, 20.0, 30.0})
            t.add("seeds", Shape::Cap, 1.25, 5000.0, 0.0, H, 0.7, seed);
    // Long pulses: a heavy narrow block, slow (Π 3–6); on 0.5 m the 5 t one (Π ≈ 5; the
    // 10 t block would give Π ≈ 9.5), which reaches the base.
    t.add("long pulse", Shape::Flat, 1.0, 5000.0, 10.0, 0.0, 0.5);
    for (const double T : {0.9, 1.5})
        t.add("long pulse", Shape::Flat, 1.0, 10000.0, 10.0, 0.0, T);
    t.add("long pulse", Shape::Cap, 1.0, 10000.0, 10.0, 0.0, 0.9);
    // Short pulses: a light wide block, fast (Π down to about 0.2 on 1.5 m).
    for (const double T : {0.9, 1.5})
        for (const Shape s : {Shape::Flat, Shape::Cap})
            t.add("short pulse", s, 1.5, 2000.0, 25.0, 0.0, T);
    return t.take();
}

std::vector<Slab3dScene> slab3d_tiny_scenes() {
    Scene3dTable t;
    t.add("tiny", Slab3dShape::Flat, 0.5, 250.0, 15.0, 0.0, 0.4);
    t.add("tiny", Slab3dShape::Cap, 0.5, 250.0, 15.0, 0.0, 0.4);
    return t.take();
}

core::BlockProfile slab3d_profile(Slab3dShape shape, double D, const Slab3dStudySettings& s) {
    // The spheres' envelope: the flat block's edge rounded by d_b/2 (docs/lammps-3d.md
    // "Block"), the cap of the 2D study scaled with D.
    return shape == Slab3dShape::Flat ? core::BlockProfile::flat(D, 0.5 * s.block_sphere_diameter)
                                      : core::BlockProfile::capped_cylinder(
                                            D, s.cap_radius_ratio * D, s.cap_height_ratio * D);
}

core::ImpactModel slab3d_model(const Slab3dScene& scene, const Slab3dStudySettings& s) {
    core::ImpactModel m;
    m.block = {slab3d_profile(scene.shape, scene.diameter, s), core::Dimension::Axisymmetric3D};
    m.mass = scene.mass;
    m.impact_velocity = scene.velocity;
    m.density = s.model_density;
    m.wave_speed = s.model_wave_speed;
    m.thickness = scene.thickness;
    return m;
}

Slab3dModelReadout slab3d_model_readout(const Slab3dScene& scene, const Slab3dStudySettings& s) {
    core::SolverSettings solver;
    solver.keep_waveform = false;
    const core::ImpactSummary r = core::simulate_impact(slab3d_model(scene, s), solver).summary;
    Slab3dModelReadout m;
    m.peak_force = r.peak_force;
    m.time_to_peak = r.time_to_peak;
    m.impulse = r.impulse;
    m.first_wave_duration = r.first_wave_duration;
    m.penetration = r.penetration_at_end;
    m.pulse_duration = m.impulse / m.peak_force;
    m.round_trip_time = 2.0 * scene.thickness / s.model_wave_speed; // 1D column, 2T/Vσ
    m.pulse_ratio = m.pulse_duration / m.round_trip_time;
    return m;
}

double slab3d_run_duration(const Slab3dModelReadout& model, const Slab3dStudySettings& s) {
    const double t = model.time_to_peak + s.run_round_trips * model.round_trip_time +
                     s.run_pulse_durations * model.pulse_duration + s.run_margin;
    const double dt = Scene3dDefinition{}.output_interval;
    return std::min(std::ceil(t / dt - 1e-9) * dt, s.max_run_duration);
}

namespace {

// The words of a line, white space folded.
std::vector<std::string> words_of(const std::string& line) {
    std::vector<std::string> w;
    std::size_t i = 0;
    while (i < line.size()) {
        const std::size_t b = line.find_first_not_of(" \t\r", i);
        if (b == std::string::npos)
            break;
        const std::size_t e = std::min(line.find_first_of(" \t\r", b), line.size());
        w.push_back(line.substr(b, e - b));
        i = e;
    }
    return w;
}

bool is_name_char(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

// Whether `text` names the compute or variable `name` as a whole word (c_NAME, v_NAME,
// ${NAME}, or NAME inside $(...); the word test is enough for the scripts' names).
bool uses_name(const std::string& text, const std::string& name) {
    for (std::size_t at = text.find(name); at != std::string::npos; at = text.find(name, at + 1)) {
        const std::size_t end = at + name.size();
        if ((at == 0 || !is_name_char(text[at - 1]) ||
             (at >= 2 && (text[at - 1] == '_') && (text[at - 2] == 'c' || text[at - 2] == 'v') &&
              (at == 2 || !is_name_char(text[at - 3])))) &&
            (end == text.size() || !is_name_char(text[end])))
            return true;
    }
    return false;
}

} // namespace

std::string slab3d_cache_text(const std::string& script) {
    struct Line {
        std::string text;    ///< the words joined by one space
        std::string defines; ///< a compute's or variable's name, else ""
        bool kept = false;
    };
    std::vector<Line> lines;
    std::istringstream in(script);
    for (std::string raw; std::getline(in, raw);) {
        const std::vector<std::string> w = words_of(raw);
        if (w.empty() || w[0][0] == '#')
            continue; // blank lines and comments
        const bool output_fix = w[0] == "fix" && w.size() > 3 &&
                                (w[3] == "print" || w[3] == "ave/time"); // write, never push
        if (w[0] == "print" || w[0] == "thermo" || w[0] == "thermo_style" || output_fix)
            continue; // read-outs
        Line l;
        for (const std::string& word : w)
            l.text += (l.text.empty() ? "" : " ") + word;
        const bool named = (w[0] == "compute" || w[0] == "variable") && w.size() > 1;
        l.defines = named ? w[1] : std::string();
        l.kept = !named;
        lines.push_back(std::move(l));
    }
    // A compute or variable is kept once a kept line uses it, until nothing changes.
    for (bool changed = true; changed;) {
        changed = false;
        for (Line& l : lines)
            if (!l.kept && std::any_of(lines.begin(), lines.end(), [&](const Line& k) {
                    return k.kept && uses_name(k.text, l.defines);
                }))
                changed = l.kept = true;
    }
    std::string out;
    for (const Line& l : lines)
        if (l.kept)
            out += l.text + "\n";
    return out;
}

std::string slab3d_cache_hash(const std::string& text) {
    return fmt::format("{:016x}", core::fnv1a(text));
}

std::string Slab3dPackingKey::label() const {
    return fmt::format("D{}_T{}_s{}", number_text(diameter), number_text(thickness), seed);
}

Slab3dPackingKey slab3d_packing_key(const Slab3dScene& scene) {
    return {scene.diameter, scene.thickness, scene.seed};
}

std::vector<Slab3dPackingKey> slab3d_packings(const std::vector<Slab3dScene>& scenes) {
    std::vector<Slab3dPackingKey> out;
    for (const Slab3dScene& s : scenes)
        if (std::find(out.begin(), out.end(), slab3d_packing_key(s)) == out.end())
            out.push_back(slab3d_packing_key(s));
    return out;
}

Scene3dDefinition slab3d_cushion_definition(const Slab3dPackingKey& key,
                                            const Slab3dStudySettings& s) {
    Scene3dDefinition d;
    const double D = key.diameter;
    d.block.profile = slab3d_profile(Slab3dShape::Cap, D, s); // the taller block: box height
    d.block.sphere_diameter = s.block_sphere_diameter;
    d.cushion_width = std::ceil(s.width_ratio * D * 10.0 - 1e-9) / 10.0; // up to 0.1 m
    d.thickness = key.thickness;
    d.d_max = D / s.size_ratio;
    d.d_min = s.grain_ratio * d.d_max;
    d.wave_speed = s.chain_wave_speed;
    d.settle_time = s.settle_time;
    d.rings = s.rings;
    d.seed = key.seed;
    // The pour the recorded study ran (docs/slab3d/README.md: e = 0.52–0.58), not the one
    // aimed at the target: its cushions are cached by the pour script's text.
    d.deposition = Deposition::Free;
    // The top layer of the pour must land and come to rest: its free fall and a margin.
    d.deposition_time = 100.0; // provisional (the longest allowed), for the fill height
    const double fall = std::sqrt(2.0 * derive(d).fill_height / u::standard_gravity); // t = √(2h/g)
    d.deposition_time = std::max(s.deposition_time, fall + s.deposition_margin);
    return d;
}

Scene3dDefinition slab3d_pour_definition(const Slab3dPackingKey& key,
                                         const Slab3dStudySettings& s) {
    Slab3dStudySettings soft = s;
    soft.chain_wave_speed = slab3d_resettles(s) ? s.pour_wave_speed : s.chain_wave_speed;
    return slab3d_cushion_definition(key, soft);
}

bool slab3d_resettles(const Slab3dStudySettings& s) {
    return s.pour_wave_speed > 0.0 && s.pour_wave_speed != s.chain_wave_speed;
}

Scene3dDefinition slab3d_definition(const Slab3dScene& scene, const Slab3dStudySettings& s) {
    Scene3dDefinition d = slab3d_cushion_definition(slab3d_packing_key(scene), s);
    d.block.profile = slab3d_profile(scene.shape, scene.diameter, s);
    d.block.mass = scene.mass;
    d.block.velocity = scene.velocity;
    d.impact_duration = scene.run_duration > 0.0
                            ? scene.run_duration
                            : slab3d_run_duration(slab3d_model_readout(scene, s), s);
    // A heavy block on a thin cushion presses grains through the base (soft contacts):
    // counted, not fatal (docs/slab3d/README.md "Blocks that reach the base").
    d.ignore_lost_grains = true;
    return d;
}

namespace {

/// The samples as the 2D read-outs take them: times from the contact, the 1 ms moving
/// averages (seed paper Sect. 2.3), F_t over static, S and v.
std::vector<dem::DemSample> dem_samples(const Scene3dRun& run, const Scene3dReadout& r,
                                        const Scene3dDefinition& def, double contact_z) {
    const int h = static_cast<int>(std::lround(0.5e-3 / def.output_interval));
    std::vector<double> ff, ft;
    for (const Scene3dSample& s : run.samples) {
        ff.push_back(s.block_force);
        ft.push_back(s.base_force);
    }
    const std::vector<double> ff_avg = scene3d_moving_average(ff, h); // as read_run
    const std::vector<double> ft_avg = scene3d_moving_average(ft, h);
    std::vector<dem::DemSample> out(run.samples.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
        const Scene3dSample& s = run.samples[i];
        out[i].time = s.time - r.contact_time;
        out[i].impact_force = s.block_force;
        out[i].impact_force_avg = ff_avg[i];
        out[i].transmitted_force = s.base_force;
        out[i].transmitted_force_avg = ft_avg[i];
        out[i].transmitted_dynamic_avg = ft_avg[i] - r.static_base_force;
        out[i].penetration = contact_z - s.block_bottom;
        out[i].velocity = s.block_velocity;
    }
    return out;
}

/// From the contact on, one sample every `interval` (the samples are 0.5 ms apart).
std::vector<Slab3dWaveformPoint> every_interval(const std::vector<dem::DemSample>& s,
                                                double interval) {
    std::vector<Slab3dWaveformPoint> out;
    double next = interval;
    for (const dem::DemSample& x : s)
        if (x.time >= next - 1e-9) {
            out.push_back(
                {x.time, x.impact_force_avg, x.transmitted_dynamic_avg, x.penetration, x.velocity});
            next = std::floor(x.time / interval + 1e-6) * interval + interval;
        }
    return out;
}

/// First sample from the contact on with `value(sample) >= level`; -1 if none.
template <class F>
double first_time_at(const std::vector<dem::DemSample>& s, double level, F value) {
    for (const dem::DemSample& x : s)
        if (x.time >= 0.0 && value(x) >= level)
            return x.time;
    return -1.0;
}

void read_base_reach(const Scene3dRun& run, const std::vector<dem::DemSample>& s, double d_max,
                     Slab3dSceneResult& out) {
    out.min_clearance = run.samples.front().block_bottom;
    for (const StepForce& st : run.steps)
        out.min_clearance = std::min(out.min_clearance, st.z_low);
    double end = s.back().time + 1.0;
    for (std::size_t i = 0; i < s.size(); ++i)
        if (s[i].time >= 0.0 && run.samples[i].block_bottom <= d_max) {
            out.reached_base = true;
            out.base_reach_time = s[i].time;
            end = s[i].time;
            break;
        }
    for (const dem::DemSample& x : s)
        if (x.time < end) {
            out.peak_impact_before_base = std::max(out.peak_impact_before_base, x.impact_force_avg);
            out.peak_transmitted_before_base =
                std::max(out.peak_transmitted_before_base, x.transmitted_dynamic_avg);
        }
}

} // namespace

Slab3dSceneResult slab3d_read_scene(const Slab3dScene& scene, const Slab3dStudySettings& settings,
                                    const Scene3dRun& run, std::size_t grains_at_end) {
    const Scene3dDefinition def = slab3d_definition(scene, settings);
    const Scene3dDerived dv = derive(def);
    Slab3dSceneResult r;
    r.scene = scene;
    r.settings = settings;
    r.packing = slab3d_packing_key(scene).label();
    r.width = def.cushion_width;
    r.d_min = def.d_min;
    r.d_max = def.d_max;
    r.normal_stiffness = dv.normal_stiffness;
    r.time_step = dv.time_step;
    r.run_duration = def.impact_duration;
    r.model = slab3d_model_readout(scene, settings);
    r.settle = run.settle;
    r.guards_measured = run.guards_measured;
    r.grains_lost =
        run.settle.sand_spheres > grains_at_end ? run.settle.sand_spheres - grains_at_end : 0;
    r.dem = read_run(run, def);
    double contact_z = run.steps.front().z_low;
    for (const StepForce& st : run.steps)
        if (st.time <= r.dem.contact_time)
            contact_z = st.z_low;
    const std::vector<dem::DemSample> s = dem_samples(run, r.dem, def, contact_z);
    r.first_wave_end =
        dem::read_first_wave(s, r.dem.peak_block_force, r.dem.time_to_peak_block).end;
    read_base_reach(run, s, def.d_max, r);
    // The wave's own fronts: half of the peaks before the block nears the base.
    const double t_ff = first_time_at(s, 0.5 * r.peak_impact_before_base,
                                      [](const dem::DemSample& x) { return x.impact_force_avg; });
    const double t_ft =
        first_time_at(s, 0.5 * r.peak_transmitted_before_base,
                      [](const dem::DemSample& x) { return x.transmitted_dynamic_avg; });
    if (t_ff >= 0.0 && t_ft > t_ff) {
        r.front_travel_time = t_ft - t_ff;
        r.front_wave_speed = scene.thickness / r.front_travel_time;
    }
    r.force_ratio = r.dem.peak_base_force_over_static / r.dem.peak_block_force;
    r.ratio_to_model = r.dem.peak_base_force_over_static / r.model.peak_force;
    r.waveform = every_interval(s, settings.waveform_interval);
    return r;
}

void assign_packing_wave_speeds(std::vector<Slab3dSceneResult>& results) {
    // A front speed counts if it lies within [c/2, 3 c] of the chain speed c behind k_n: a
    // half-rise read on a block force that keeps rising to the base strike gives none or
    // a spurious one.
    const auto valid = [](const Slab3dSceneResult& r) {
        const double c = r.settings.chain_wave_speed;
        return r.front_wave_speed >= 0.5 * c && r.front_wave_speed <= 3.0 * c;
    };
    std::map<std::string, std::pair<double, int>> sum;
    double all = 0.0;
    int n_all = 0;
    for (const Slab3dSceneResult& r : results)
        if (valid(r)) {
            sum[r.packing].first += r.front_wave_speed;
            ++sum[r.packing].second;
            all += r.front_wave_speed;
            ++n_all;
        }
    for (Slab3dSceneResult& r : results) {
        const auto it = sum.find(r.packing);
        r.packing_wave_speed_scenes = it == sum.end() ? 0 : it->second.second;
        r.packing_wave_speed = it != sum.end() ? it->second.first / it->second.second
                               : n_all > 0     ? all / n_all // the study's mean
                                               : 0.0;
    }
}

namespace {

std::string si(double x) {
    if (!std::isfinite(x))
        throw ComputationError("slab3d study: a non-finite value in the scene table");
    return fmt::format("{:.10g}", x);
}
std::string optional_si(bool found, double x) {
    return found ? si(x) : std::string();
}
double peak_pressure(const Scene3dReadout& d) {
    double p = 0.0;
    for (double x : d.peak_ring_pressure)
        p = std::max(p, x);
    return p;
}

} // namespace

std::vector<std::pair<std::string, std::string>> slab3d_scene_row(const Slab3dSceneResult& r) {
    const Slab3dScene& s = r.scene;
    const Slab3dStudySettings& settings = r.settings;
    const bool cap = s.shape == Slab3dShape::Cap;
    const Scene3dReadout& d = r.dem;
    const Slab3dModelReadout& m = r.model;
    const Scene3dDefinition def; // the contact law's defaults (docs/lammps-3d.md)
    return {
        {"id", s.id},
        {"group", s.group},
        {"shape", slab3d_shape_keyword(s.shape)},
        {"D_m", si(s.diameter)},
        {"M_kg", si(s.mass)},
        {"v0_m_s", si(s.velocity)},
        {"drop_height_m", si(s.drop_height)},
        {"T_m", si(s.thickness)},
        {"W_m", si(r.width)},
        {"seed", std::to_string(s.seed)},
        {"packing", r.packing},
        {"D_over_dmax", si(s.diameter / r.d_max)},
        {"d_min_m", si(r.d_min)},
        {"d_max_m", si(r.d_max)},
        {"D_over_T", si(s.diameter / s.thickness)},
        {"cap_radius_m", cap ? si(settings.cap_radius_ratio * s.diameter) : std::string()},
        {"cap_height_m", cap ? si(settings.cap_height_ratio * s.diameter) : std::string()},
        {"edge_radius_m", si(0.5 * settings.block_sphere_diameter)},
        {"grain_density_kg_m3", si(def.grain_density)},
        {"chain_wave_speed_m_s", si(settings.chain_wave_speed)},
        {"normal_stiffness_N_m", si(r.normal_stiffness)},
        {"shear_stiffness_N_m", si(def.stiffness_ratio * r.normal_stiffness)},
        {"damping_ratio", si(def.damping_ratio)},
        {"friction", si(def.friction)},
        {"time_step_s", si(r.time_step)},
        {"run_duration_s", si(r.run_duration)},
        {"grains", std::to_string(r.settle.sand_spheres)},
        {"density_kg_m3", si(r.settle.window_dry_density)},
        {"void_ratio", si(r.settle.window_void_ratio)},
        {"settle_max_speed_m_s", si(r.settle.max_speed)},
        {"wave_speed_m_s", si(r.packing_wave_speed)},
        {"wave_speed_scenes", std::to_string(r.packing_wave_speed_scenes)},
        {"model_density_kg_m3", si(settings.model_density)},
        {"model_wave_speed_m_s", si(settings.model_wave_speed)},
        {"model_peak_impact_N", si(m.peak_force)},
        {"model_time_to_peak_s", si(m.time_to_peak)},
        {"model_impulse_N_s", si(m.impulse)},
        {"model_first_wave_duration_s", si(m.first_wave_duration)},
        {"model_penetration_m", si(m.penetration)},
        {"model_penetration_over_T", si(m.penetration / s.thickness)},
        {"model_pulse_duration_s", si(m.pulse_duration)},
        {"round_trip_time_s", si(m.round_trip_time)},
        {"pulse_ratio", si(m.pulse_ratio)},
        {"dem_peak_impact_N", si(d.peak_block_force)},
        {"dem_time_to_peak_s", si(d.time_to_peak_block)},
        {"dem_first_wave_end_s", si(r.first_wave_end)},
        {"dem_peak_transmitted_dynamic_N", si(d.peak_base_force_over_static)},
        {"dem_peak_transmitted_N", si(d.peak_base_force)},
        {"dem_static_transmitted_N", si(d.static_base_force)},
        {"dem_time_to_peak_transmitted_s", si(d.time_to_peak_base)},
        {"force_ratio", si(r.force_ratio)},
        {"transmitted_over_model_impact", si(r.ratio_to_model)},
        {"second_wave_found", d.second_wave_found ? "1" : "0"},
        {"second_wave_time_s", optional_si(d.second_wave_found, d.second_wave_time)},
        {"second_wave_peak_N", optional_si(d.second_wave_found, d.second_wave_peak_force)},
        {"slab_pressure_radius_50_m", optional_si(d.load_spread_found, d.load_spread_radius_50)},
        {"slab_pressure_radius_90_m", optional_si(d.load_spread_found, d.load_spread_radius_90)},
        {"peak_slab_pressure_Pa", optional_si(d.load_spread_found, peak_pressure(d))},
        {"arrival_time_s", optional_si(d.arrival_found, d.arrival_time)},
        {"wave_speed_arrival_m_s", optional_si(d.arrival_found, d.arrival_wave_speed)},
        {"front_travel_time_s", optional_si(r.front_wave_speed > 0.0, r.front_travel_time)},
        {"wave_speed_front_m_s", optional_si(r.front_wave_speed > 0.0, r.front_wave_speed)},
        {"dem_max_penetration_m", si(d.max_penetration)},
        {"dem_max_penetration_over_T", si(d.max_penetration / s.thickness)},
        {"min_clearance_m", si(r.min_clearance)},
        {"reached_base", r.reached_base ? "1" : "0"},
        {"grains_lost", std::to_string(r.grains_lost)},
        {"base_reach_time_s", optional_si(r.reached_base, r.base_reach_time)},
        {"dem_peak_impact_before_base_N", si(r.peak_impact_before_base)},
        {"dem_peak_transmitted_dynamic_before_base_N", si(r.peak_transmitted_before_base)},
        {"rebound_velocity_m_s", si(d.rebound_velocity)},
        {"final_velocity_m_s", si(d.final_velocity)},
    };
}

bool same_but_seed(const Slab3dScene& a, const Slab3dScene& b) {
    return a.shape == b.shape && a.diameter == b.diameter && a.mass == b.mass &&
           a.velocity == b.velocity && a.thickness == b.thickness;
}

RunOutputs run_slab3d_pour(const Scene3dDefinition& cushion, const RunOptions& options) {
    cushion.validate();
    return run_lammps_stages({{"pour.in", pour_script(cushion)}}, {{"pour.in", "pour.log"}},
                             options);
}

ResettleRamp slab3d_resettle_ramp(const Slab3dStudySettings& s) {
    ResettleRamp r;
    r.from_wave_speed = s.pour_wave_speed;
    r.stages = s.resettle_ramp_stages;
    r.time = s.resettle_ramp_time;
    return r;
}

RunOutputs run_slab3d_resettle(const Scene3dDefinition& cushion, const ResettleRamp& ramp,
                               const std::string& restart, const RunOptions& options) {
    cushion.validate();
    RunOptions o = options;
    o.skip_suffix = "soft.restart"; // the input, not read back
    return run_lammps_stages(
        {{"resettle.in", resettle_script(cushion, ramp)}, {"soft.restart", restart}},
        {{"resettle.in", "resettle.log"}}, o);
}

RunOutputs run_slab3d_impact(const Scene3dDefinition& def, const std::string& restart,
                             const std::string& settle_report, const RunOptions& options) {
    def.validate();
    RunOptions o = options;
    o.skip_suffix = ".restart"; // not read back: the cushion's, MBs
    return run_lammps_stages({{"impact.in", impact_script(def)},
                              {"settled.restart", restart},
                              {"settle_report.txt", settle_report}},
                             {{"impact.in", "impact.log"}}, o);
}

std::size_t slab3d_grains_at_end(const RunOutputs& out) {
    const auto it = out.files.find("impact_end.txt");
    long long n = -1;
    if (it == out.files.end() ||
        std::sscanf(it->second.c_str(), "sand_spheres_end %lld", &n) != 1 || n < 0)
        throw ComputationError(out.folder + ": impact_end.txt missing or without "
                                            "'sand_spheres_end N'");
    return static_cast<std::size_t>(n);
}

Scene3dRun parse_slab3d_impact(const RunOutputs& out, const Scene3dDefinition& def) {
    const auto text = [&](const std::string& name) {
        const auto it = out.files.find(name);
        if (it == out.files.end())
            throw ComputationError(out.folder + ": no " + name + " (the impact run wrote none)");
        return OutputText{name, it->second};
    };
    RunOutputTexts texts{text("samples.txt"),  text("rings.txt"),         text("forces_step.txt"),
                         text("complete.txt"), text("settle_report.txt"), {}};
    // The physics guards where the run wrote them (the recorded study's runs predate them).
    if (out.files.count(scene3d_guards_file) != 0)
        texts.guards = text(scene3d_guards_file);
    return parse_run_output(texts, def);
}

} // namespace rockshed::lammps
