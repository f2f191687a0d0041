#pragma once
// The cushion of the paper's scene (seed paper Sect. 2.2, Fig. 3a; Sect. 2.4): clumps
// deposited under gravity into a box of fixed boundary discs, with a lowered
// interparticle friction during deposition to densify, trimmed to the thickness T,
// settled to rest with the production friction. A packing is turned into a documented
// text (docs/dem.md "Packing file") and back; files and the cache are the io library's.
#include "rockshed/dem/contact_law.hpp"
#include "rockshed/dem/time_step.hpp"
#include "rockshed/dem/world.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace rockshed::dem {

struct PackingParams {
    double width = 5.0;       ///< W [m] (seed paper Sect. 2.2)
    double thickness = 0.9;   ///< T [m] (seed paper Sect. 2.2)
    double d_min = 0.02;      ///< smallest disc diameter of a clump [m] (Table 1)
    double d_max = 0.04;      ///< largest disc diameter of a clump [m] (Table 1)
    double density = 2650.0;  ///< ρ_s [kg/m³] (Table 1)
    ContactMaterial material; ///< production contact law (Table 1)
    /// Friction coefficient during deposition [-]; lower packs denser (Sect. 2.4: the
    /// void ratio is adjusted by the interparticle friction during packing).
    double deposition_friction_coefficient = 0.06;
    double boundary_disc_diameter = 0.02; ///< fixed boundary discs [m] (docs/dem.md)
    double time_step = 5.0e-5;            ///< Δt during packing [s] (checked against the limit)
    double target_void_ratio = 0.23;      ///< sizes the number of clumps; reported against [-]
    /// Regenerate with the deposition friction adjusted (secant on the interior void
    /// ratio, within [0, production μ]) until e_interior is within
    /// void_ratio_tolerance of the target, or max_calibration_runs.
    bool calibrate_deposition_friction = false;
    double void_ratio_tolerance = 0.005; ///< [-]
    int max_calibration_runs = 5;        ///< packings generated at most when calibrating
    double fill_factor = 1.12;           ///< generated solid area / the target's [-], > 1: trimmed
    double rest_speed = 0.01;            ///< settled when every clump is slower [m/s]
    /// Deposition ends (and the trim happens) when every clump is slower [m/s]; looser
    /// than rest_speed since the settling phase follows anyway.
    double deposition_rest_speed = 0.05;
    double max_deposition_time = 4.0; ///< deposition stops here even if not at rest [s]
    double max_settle_time = 1.0;     ///< settling stops here even if not at rest [s]
    double interior_margin = 0.1;     ///< interior window: this far from sides, base, top [m]
    std::uint64_t seed = 1;           ///< random sizes, orientations and positions
};

/// The most discs a packing may have: 200 000, about 40 times the seed paper's cushion
/// (5 270 discs, docs/dem.md). From memory and time: a disc with its contacts and
/// neighbour pairs is about 0.5 kB, so 200 000 are ~0.1 GB, and packing them takes of
/// the order of an hour on one core. Checked before anything is allocated.
inline constexpr double max_packing_discs = 2.0e5;

/// The number of discs a packing will have at most: the clumps drawn until their solid
/// area reaches fill_factor W T / (1 + e_target), each of three discs of at least d_min
/// (docs/dem.md "Packing"), and the boundary's line of discs (base and both sides).
double packing_disc_estimate(const PackingParams& params);

/// Throws ParameterError (key = field name) for impossible parameters, and (key
/// "width") for a cushion past max_packing_discs.
void validate(const PackingParams& params);

/// Solid fraction of a window, from the exact disc ∩ rectangle areas.
struct WindowMeasure {
    double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0; ///< window [m]
    double solid_area = 0.0;                       ///< [m²] per metre of depth
    double void_ratio = 0.0;                       ///< e = (A − A_s)/A_s [-]
    double dry_density = 0.0; ///< ρ_s A_s / A [kg/m³] per metre of depth (2D)
};

struct PackingReport {
    std::size_t clumps = 0;                ///< free clumps in the cushion
    std::size_t discs = 0;                 ///< all discs, boundary included
    std::size_t boundary_discs = 0;        ///< fixed boundary discs
    WindowMeasure interior;                ///< window interior_margin inside the box
    WindowMeasure box;                     ///< [0, W] × [0, T]
    double surface_height = 0.0;           ///< mean top of the cushion over columns of d_max [m]
    double deposition_time = 0.0;          ///< simulated deposition time [s]
    double settle_time = 0.0;              ///< simulated settling time [s]
    bool deposition_at_rest = false;       ///< reached deposition_rest_speed in time
    bool settled_at_rest = false;          ///< reached rest_speed before max_settle_time
    double max_speed = 0.0;                ///< fastest clump at the end [m/s]
    double max_overlap_ratio = 0.0;        ///< δ / r_min seen during packing [-]
    double runtime_s = 0.0;                ///< wall clock of the generation [s], all runs
    double deposition_friction_used = 0.0; ///< μ of the deposition of this packing [-]
    int calibration_runs = 1;              ///< packings generated (1 without calibration)
    bool target_reached = false;           ///< |e_interior − target| <= void_ratio_tolerance
};

struct PackedContact {
    std::uint32_t disc_i = 0, disc_j = 0; ///< disc indices in body order, i < j
    double nx = 0.0, ny = 0.0;            ///< normal from i to j [-]
    double shear_spring_force = 0.0;      ///< [N]
};

struct Packing {
    PackingParams params;
    /// Boundary discs first (role Base, LeftWall or RightWall), then clumps; discs at
    /// their world positions, density params.density.
    std::vector<BodyDef> bodies;
    std::vector<PackedContact> contacts; ///< shear history, so a load continues exactly
    PackingReport report;
};

/// Progress of a long generation (for stderr in the CLI; the library never prints).
struct PackingProgress {
    const char* phase = ""; ///< "deposit" | "settle"
    double time = 0.0;      ///< simulated time in the phase [s]
    double max_speed = 0.0; ///< fastest clump [m/s]
    std::size_t clumps = 0;
};
using ProgressCallback = std::function<void(const PackingProgress&)>;

/// The loosest interior void ratio of a settled cushion: a 2D packing of these clumps lies
/// near 0.2 (0.22 for the small box, 0.23 the paper's target); 1 is four times that, a
/// cushion whose grains were still falling or scattered when the time limits ran out.
inline constexpr double max_settled_void_ratio = 1.0;

/// Throws ComputationError naming the cause when the report is of a cushion that never
/// settled (interior void ratio above max_settled_void_ratio, or not finite): such a
/// packing is neither used nor cached.
void require_settled(const PackingReport& report, const PackingParams& params);

/// Generates the packing. Deterministic for the same params (seed included). Throws
/// ComputationError for a cushion that never settled (require_settled).
Packing generate_packing(const PackingParams& params, const ProgressCallback& progress = {});

/// A world holding the packing (bodies, velocities and contact history), with the
/// given settings (the production Δt and material, typically).
World make_world(const Packing& packing, const WorldSettings& settings);
/// The world's bodies and contacts as a packing (params and report copied from `like`).
Packing extract_packing(const World& world, const Packing& like);

/// Void ratio and dry density of the free discs of `world` in a window.
WindowMeasure measure_window(const World& world, double density, double x0, double x1, double y0,
                             double y1);

/// Fills the counts and measures of `report` (clumps, discs, box, interior window,
/// surface height) from the world.
void measure_packing(const World& world, const PackingParams& params, PackingReport& report);

/// Canonical text of every parameter that changes the packing (the cache key's input).
std::string packing_key_text(const PackingParams& params);
/// 16 hex digits of FNV-1a 64 of the key text.
std::string packing_key(const PackingParams& params);

/// The packing file's text (docs/dem.md "Packing file"): exact round trip of every
/// number, the parameters with their key, the report, bodies with their boundary
/// role, and the contact history.
std::string packing_to_text(const Packing& packing);
/// Parses a packing file's text; `source` names it in errors. Throws ComputationError
/// "source:line: packing file: ..." on a malformed text, an unknown format version
/// (files of another version are never read as this one) or parameters that do not
/// match their key. The measures of the report are recomputed from the bodies.
Packing packing_from_text(std::string_view text, const std::string& source);

/// The lightest body of a cushion, a clump of d_min: its contact masses set the
/// stability limit before any packing exists (time_step.hpp).
ContactMass lightest_clump(const PackingParams& params);

} // namespace rockshed::dem
