#pragma once
// `dem calibrate`: the cushion's stress-wave velocity by three definitions on the
// calibration scenes of a case, over several packing seeds, and the one Vσ recommended
// for the model; with a target Vσ, the contact stiffness k_n that gives it.
//
//   arrival:  T / t_p of the free fall (seed paper Sect. 2.4, Fig. 5);
//   loading:  σ = ρ Vσ v fitted over the plateaus of constant-velocity runs, each
//             before the wave reflected from the base is back (Sects. 3–4);
//   waveform: the Vσ with which the model on the DEM's scene best reproduces the DEM's
//             free-fall first wave (least squares on the moving average).
// The recommendation: each definition's mean Vσ is run in the model against each seed's
// free fall and scored by |peak error| + first-wave L2, averaged over the seeds; the
// lowest score is recommended (docs/validation.md "Which Vσ for the model").
#include "rockshed/dem/calibration.hpp"
#include "rockshed/studies/ensemble.hpp"
#include "rockshed/studies/model_vs_dem.hpp"
#include "rockshed/studies/scene_case.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace rockshed::studies {

/// One packing seed's calibration.
struct SeedCalibration {
    std::uint64_t seed = 0;
    dem::WaveSpeedCalibration calibration; ///< free fall, loading runs and their fit
    double first_wave_end = 0.0;           ///< of the free fall [s]
    core::ImpactModel model;               ///< on the DEM's scene with this packing's ρ
    WaveformFit waveform;                  ///< the waveform Vσ on this seed's free fall
};

/// One definition scored as the model's Vσ.
struct DefinitionScore {
    dem::WaveSpeedDefinition definition = dem::WaveSpeedDefinition::Arrival;
    SeedStatistics wave_speed;      ///< over the seeds [m/s]
    std::vector<CheckRun> per_seed; ///< the model at the mean Vσ against each seed's free fall
    double score = 0.0;             ///< mean over the seeds of |peak error| + L2 [-]
    CheckRun against_mean;          ///< the model at the mean Vσ against the mean DEM
};

struct CalibrationResult {
    std::vector<std::uint64_t> seeds;  ///< in order, the first the case's
    std::vector<SeedCalibration> runs; ///< per seed
    SeedStatistics peak_force;         ///< the free fall's peak impact force [N/m]
    SeedStatistics density;            ///< ρ of the packings [kg/m³]
    dem::DemRunResult mean_dem;        ///< the mean free fall (mean_free_fall)
    double mean_first_wave_end = 0.0;  ///< [s]
    core::ImpactModel model;           ///< on the DEM's scene with the mean ρ
    /// Arrival, loading, waveform, in this order.
    std::vector<DefinitionScore> definitions;
    std::size_t recommended = 0;                ///< index of the lowest score
    std::optional<dem::StiffnessSearch> search; ///< k_n for c.calibration.target_wave_speed
    double runtime_s = 0.0;                     ///< wall clock of the whole calibration [s]
    std::string engine_name = "embedded";       ///< the DEM engine (SceneCase::engine_name)

    const DefinitionScore& recommendation() const { return definitions.at(recommended); }
    const DefinitionScore& definition(dem::WaveSpeedDefinition d) const;
};

/// Progress: what runs now ("seed 2: free fall", …). Called from the worker threads,
/// one call at a time.
using StudyProgress = std::function<void(const std::string&)>;

/// Runs the calibration scenes (calibration_scenes(c)) on c.calibration.seeds packing
/// seeds from the case's (packings of each from `packings`) on `jobs` threads (0 = all
/// cores): first the free falls, then the loading runs sized by each seed's arrival
/// speed; then the waveform fits and the scores. The results are bit-identical for any
/// `jobs`. With a target Vσ, the k_n search on the first seed's packing by the case's
/// definition. Throws ParameterError (key "seeds") for 0 seeds, and what the DEM throws.
CalibrationResult run_calibration(const SceneCase& c, const PackingSource& packings,
                                  unsigned jobs = 1, const StudyProgress& progress = {},
                                  const dem::CalibrationCallbacks& search_callbacks = {});

/// The mean free falls of `scenes` over `seeds` packing seeds each (from each scene's
/// own seed), run together on `jobs` threads; bit-identical for any `jobs`.
struct SceneEnsemble {
    std::vector<std::uint64_t> seeds;
    std::vector<dem::DemRunResult> runs; ///< per seed
    dem::DemRunResult mean;              ///< mean_free_fall(runs)
    double mean_first_wave_end = 0.0;    ///< [s]
    SeedStatistics peak_force;           ///< [N/m]
    SeedStatistics density;              ///< [kg/m³]
};
std::vector<SceneEnsemble> run_free_fall_ensembles(const std::vector<SceneCase>& scenes,
                                                   std::size_t seeds, const PackingSource& packings,
                                                   unsigned jobs,
                                                   const StudyProgress& progress = {});

/// The free-fall scene of a case (the case's block at its scene's velocity).
SceneCase free_fall_case(const SceneCase& c);

/// The loading runs of one packing seed in run_calibration: the flat punch of
/// calibration_scenes(c) at each of its velocities, each run sized by that seed's free-fall
/// arrival speed T/t_p [m/s] (sc.wave_speed_guess if it is not > 0). In velocity order.
std::vector<SceneCase> loading_cases(const SceneCase& c, std::uint64_t seed, double arrival);

} // namespace rockshed::studies
