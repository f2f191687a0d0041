// The thickness study of the load on the slab: the scene table, the model's Π of every
// scene, the DEM runs in parallel and their read-outs (docs/slab-load.md).
#include "rockshed/studies/slab_study.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/core/units.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace rockshed::studies {

const char* slab_shape_keyword(SlabBlockShape shape) {
    return shape == SlabBlockShape::Flat ? "flat" : "cap";
}

dem::PackingParams slab_paper_packing() {
    dem::PackingParams p; // Table 1 grains, contact law and density by default
    // tan 3.43°, as the case reader converts the example's angle (the same packing key).
    p.deposition_friction_coefficient = std::tan(units::deg_to_rad(3.43));
    return p;
}

namespace {

// The table's rows in the order they are written.
class SceneTable {
  public:
    void add(std::string id, const char* group, SlabBlockShape shape, double D, double M, double v0,
             double T, std::uint64_t seed = 1) {
        scenes_.push_back({std::move(id), group, shape, D, M, v0, T, seed});
    }
    std::vector<SlabScene> take() { return std::move(scenes_); }

  private:
    std::vector<SlabScene> scenes_;
};

std::string number_text(double x) {
    std::string s = std::to_string(x);
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.')
        s += '0';
    return s;
}

std::string thickness_id(const char* prefix, double T) {
    return std::string(prefix) + "_T" + number_text(T);
}

} // namespace

SlabScene slab_central_scene() {
    // Seed paper Sect. 5.2.1: type 2, D = 1 m, 2000 kg/m, the manual's 28 m/s, T = 0.9 m.
    return {"type2_T0.9_s1", "type 2 T sweep", SlabBlockShape::Cap, 1.0, 2000.0, 28.0, 0.9, 1};
}

std::vector<SlabScene> slab_study_scenes(bool quick) {
    using Shape = SlabBlockShape;
    SceneTable t;
    const SlabScene c = slab_central_scene();
    if (quick) {
        for (std::uint64_t seed = 1; seed <= 3; ++seed)
            t.add("type2_T0.9_s" + std::to_string(seed), "seeds", Shape::Cap, c.diameter, c.mass,
                  c.velocity, c.thickness, seed);
        t.add("type1_T0.5", "type 1 T sweep", Shape::Flat, 1.0, 2000.0, 28.0, 0.5);
        return t.take();
    }
    const double thicknesses[] = {0.5, 0.7, 0.9, 1.2, 1.5};
    // The paper's type 1 and type 2 blocks (Sect. 5.2.1) over the whole T range.
    for (const double T : thicknesses)
        t.add(thickness_id("type1", T), "type 1 T sweep", Shape::Flat, 1.0, 2000.0, 28.0, T);
    for (const double T : thicknesses)
        t.add(thickness_id("type2", T) + "_s1", "type 2 T sweep", Shape::Cap, c.diameter, c.mass,
              c.velocity, T);
    // More packings of the central case: the scatter over seeds.
    for (std::uint64_t seed = 2; seed <= 5; ++seed)
        t.add("type2_T0.9_s" + std::to_string(seed), "seeds", Shape::Cap, c.diameter, c.mass,
              c.velocity, c.thickness, seed);
    // Sect. 3: flat blocks of 3000 kg/m from H = 30 m, D = 0.5 … 2 m on T = 0.9 m, and the
    // widest also on the thinnest and the thickest cushion.
    const double v_sect3 = std::sqrt(2.0 * units::standard_gravity * 30.0); // v0 = √(2 g H)
    for (const double D : {0.5, 1.0, 1.5, 2.0})
        t.add("sect3_D" + number_text(D) + "_T0.9", "Sect. 3 flat", Shape::Flat, D, 3000.0, v_sect3,
              0.9);
    for (const double T : {0.5, 1.5})
        t.add(thickness_id("sect3_D2.0", T), "Sect. 3 flat", Shape::Flat, 2.0, 3000.0, v_sect3, T);
    // The same short-pulse and long-pulse blocks on three thicknesses (docs/slab-load.md
    // "The scene table"): light wide blocks fast (t_pulse 3–5 ms), heavy narrow ones slow
    // (t_pulse ≈ 50 ms).
    for (const double T : {0.5, 0.9, 1.5}) {
        t.add(thickness_id("short_flat", T), "short pulse", Shape::Flat, 2.0, 1250.0, 28.0, T);
        t.add(thickness_id("short_cap", T), "short pulse", Shape::Cap, 2.0, 500.0, 28.0, T);
        t.add(thickness_id("long_flat", T), "long pulse", Shape::Flat, 1.0, 8000.0, 5.0, T);
        t.add(thickness_id("long_cap", T), "long pulse", Shape::Cap, 1.0, 4000.0, 5.0, T);
    }
    return t.take();
}

SceneCase slab_scene_case(const SlabScene& scene, const SlabStudySettings& settings) {
    const double D = scene.diameter;
    const double size_ratio = D / settings.packing.d_max;
    if (!(size_ratio >= settings.lowest_size_ratio))
        throw ParameterError("diameter", scene.id + ": D / d_max = " + std::to_string(size_ratio) +
                                             " is below the study's lowest " +
                                             std::to_string(settings.lowest_size_ratio));
    core::ShapeParameters shape;
    shape.diameter = D;
    if (scene.shape == SlabBlockShape::Flat) {
        shape.kind = core::ShapeKind::Flat;
    } else {
        shape.kind = core::ShapeKind::Cap;
        shape.cap_radius = settings.cap_radius_ratio * D;
        shape.cap_height = settings.cap_height_ratio * D;
    }
    SceneCase c;
    c.envelope = dem::envelope_profile(shape, 0.5 * settings.surface_disc_diameter);
    c.model.block = {c.envelope, core::Dimension::Plane2D};
    c.model.mass = scene.mass;
    c.model.impact_velocity = scene.velocity;
    c.model.density = settings.density;
    c.model.wave_speed = settings.wave_speed;
    c.model.thickness = scene.thickness;

    c.packing = settings.packing;
    c.packing.width = settings.width > 0.0 ? settings.width : dem::default_cushion_width(D);
    c.packing.thickness = scene.thickness;
    c.packing.seed = scene.seed;
    c.world = settings.world;
    c.world.material = c.packing.material;

    c.scene = settings.scene;
    c.scene.block.profile = core::make_profile(shape);
    c.scene.block.mass = scene.mass;
    c.scene.block.surface_disc_diameter = settings.surface_disc_diameter;
    c.scene.mode = dem::LoadingMode::FreeFall;
    c.scene.velocity = scene.velocity;
    // Below the converged ratio the guard is lowered to the study's lowest; the scene
    // is flagged in the outputs (SlabSceneResult::converged).
    c.scene.min_size_ratio = size_ratio >= settings.converged_size_ratio
                                 ? settings.converged_size_ratio
                                 : settings.lowest_size_ratio;
    return c;
}

SlabModelReadout slab_model_readout(const SceneCase& c, const SlabStudySettings& settings) {
    const core::ImpactResult r =
        core::simulate_impact(model_on_dem_scene(c, settings.density), c.solver);
    SlabModelReadout m;
    m.peak_force = r.summary.peak_force;
    m.time_to_peak = r.summary.time_to_peak;
    m.impulse = r.summary.impulse;
    m.first_wave_duration = r.summary.first_wave_duration;
    m.penetration = r.summary.penetration_at_end;
    m.pulse_duration = m.impulse / m.peak_force;
    m.round_trip_time = 2.0 * c.model.thickness / settings.wave_speed; // 1D column, 2T/c
    m.pulse_ratio = m.pulse_duration / m.round_trip_time;
    return m;
}

double slab_run_duration(const SlabModelReadout& model, const SlabStudySettings& settings) {
    const double t = model.time_to_peak + settings.run_round_trips * model.round_trip_time +
                     settings.run_pulse_durations * model.pulse_duration;
    const double dt = settings.scene.output_interval;
    return std::min(std::ceil(t / dt - 1e-9) * dt, settings.max_run_duration);
}

std::vector<SlabWaveformPoint> waveform_every(const std::vector<dem::DemSample>& samples,
                                              double interval) {
    std::vector<SlabWaveformPoint> out;
    if (samples.empty() || !(interval > 0.0))
        return out;
    const double end = samples.back().time;
    std::size_t taken = samples.size(); // none yet
    for (int k = 1; k * interval <= end + 0.5 * interval; ++k) {
        const std::size_t j = dem::nearest_sample(samples, k * interval);
        if (j == taken)
            continue;
        taken = j;
        const dem::DemSample& s = samples[j];
        out.push_back(
            {s.time, s.impact_force_avg, s.transmitted_dynamic_avg, s.penetration, s.velocity});
    }
    return out;
}

namespace {

bool same_but_seed(const SlabScene& a, const SlabScene& b) {
    return a.shape == b.shape && a.diameter == b.diameter && a.mass == b.mass &&
           a.velocity == b.velocity && a.thickness == b.thickness;
}

} // namespace

SlabSeedScatter seed_scatter(const std::vector<SlabSceneResult>& results,
                             const SlabScene& central) {
    SlabSeedScatter s;
    std::vector<double> ft, ff, ratio;
    for (const SlabSceneResult& r : results)
        if (same_but_seed(r.scene, central)) {
            s.ids.push_back(r.scene.id);
            ft.push_back(r.dem.peak_transmitted_dynamic);
            ff.push_back(r.dem.peak_impact_force);
            ratio.push_back(r.dem.force_ratio);
        }
    if (s.ids.size() < 2)
        throw ParameterError("seeds", "the scatter over seeds needs at least two seeds of " +
                                          central.id + ", got " + std::to_string(s.ids.size()));
    s.transmitted = seed_statistics(ft);
    s.impact = seed_statistics(ff);
    s.ratio = seed_statistics(ratio);
    return s;
}

namespace {

void check_column_keys(const std::vector<SlabColumn>& first, const std::vector<SlabColumn>& now,
                       const std::string& id) {
    bool same = first.size() == now.size();
    for (std::size_t k = 0; same && k < now.size(); ++k)
        same = first[k].key == now[k].key;
    if (!same)
        throw std::invalid_argument("slab study: the columns of scene " + id +
                                    " are not those of the first scene");
}

} // namespace

SceneCase slab_run_case(const SlabScene& scene, const SlabStudySettings& settings) {
    SceneCase c = slab_scene_case(scene, settings);
    const double duration = slab_run_duration(slab_model_readout(c, settings), settings);
    c.scene.duration = duration;
    c.scene.max_duration = std::max(c.scene.max_duration, duration);
    return c;
}

SlabStudyResult run_slab_study(const std::vector<SlabScene>& scenes,
                               const SlabStudySettings& settings, const PackingSource& packings,
                               unsigned jobs, const EnsembleProgress& progress,
                               const SlabColumns& columns, const SlabEngines& engines) {
    SlabStudyResult out;
    std::vector<SceneCase> cases;
    for (const SlabScene& s : scenes) {
        SceneCase c = slab_run_case(s, settings);
        SlabSceneResult r;
        r.scene = s;
        r.width = c.packing.width;
        r.size_ratio = s.diameter / c.packing.d_max;
        r.converged = r.size_ratio >= settings.converged_size_ratio;
        r.thickness_ratio = s.diameter / s.thickness;
        r.model = slab_model_readout(c, settings);
        r.penetration_ratio = r.model.penetration / s.thickness;
        r.run_duration = c.scene.duration;
        if (engines)
            c.engine = engines(s);
        cases.push_back(std::move(c));
        out.scenes.push_back(std::move(r));
    }
    std::vector<dem::DemRunResult> runs = run_scenes(cases, packings, jobs, progress);
    for (std::size_t i = 0; i < runs.size(); ++i) {
        SlabSceneResult& r = out.scenes[i];
        r.dem = std::move(runs[i].summary);
        r.ratio_to_model = r.dem.peak_transmitted_dynamic / r.model.peak_force;
        r.waveform = waveform_every(runs[i].samples, settings.waveform_interval);
        // The place where a model's predictions join the DEM's row (SlabColumns).
        if (columns) {
            r.columns = columns(cases[i], r);
            check_column_keys(out.scenes.front().columns, r.columns, r.scene.id);
        }
    }
    std::size_t central_seeds = 0;
    for (const SlabSceneResult& r : out.scenes)
        central_seeds += same_but_seed(r.scene, slab_central_scene()) ? 1 : 0;
    if (central_seeds >= 2) {
        out.has_seed_scatter = true;
        out.seeds = seed_scatter(out.scenes, slab_central_scene());
    }
    return out;
}

} // namespace rockshed::studies
