#pragma once
// A finished LAMMPS run folder read back into the embedded DEM's result: the per-step
// forces and states LAMMPS wrote (steps.txt, bins.txt) sampled by the embedded probe's
// rule (t = 0 at the last step without a contact on the block, interval means by the
// trapezoid over output_interval, the base force per strip the same way), the stop
// rule of run_scene applied to the samples, and the summary made by the same
// read-outs (dem::summarize_scene). Pure: the caller hands over the files' texts.
#include "rockshed/core/geometry.hpp"
#include "rockshed/dem/packing.hpp"
#include "rockshed/dem/scene.hpp"
#include "rockshed/dem/world.hpp"

#include <map>
#include <string>
#include <vector>

namespace rockshed::lammps {

/// The files of a run folder by name (export.hpp's names), and the folder's name for
/// messages ("DIR/steps.txt:12: ...").
struct RunOutputs {
    std::string folder;
    std::map<std::string, std::string> files;
};

/// The block's contact force below which a step has no contact [-], relative to M g:
/// LAMMPS sums the block's per-atom force with gravity, so the contact force is that sum
/// less M g, exact only to round-off (about 1e-16 M g per atom).
inline constexpr double contact_force_tolerance = 1.0e-9;

/// The result of the run in the folder, for the scene it was exported from (the same
/// params, envelope, packing and world; checked against the folder's manifest). Throws
/// ComputationError naming the file and line for a malformed or incomplete folder (a
/// missing output, LAMMPS stopped before done.txt, a NaN, fewer steps than exported) and
/// for a run that left the physics (the block through the base or a wall, the energy of
/// the free bodies past twice its start: dem::PhysicsGuard's limits); never a partial
/// result.
dem::DemRunResult import_run(const RunOutputs& outputs, const dem::SceneParams& params,
                             const core::BlockProfile& envelope, const dem::Packing& packing,
                             const dem::WorldSettings& world);

/// The keys of two run manifests (rockshed.run: "key value" lines) whose values differ,
/// each as "key V (the case: W)" with "none" for a key one of them lacks; the keys in
/// `ignore` are not compared. The manifest holds the packing's key, Δt, the mode, v0,
/// the sampling, the block's width and atoms, the cushion, the contact law.
std::vector<std::string> manifest_differences(const std::string& folder_manifest,
                                              const std::string& case_manifest,
                                              const std::vector<std::string>& ignore = {});
/// Throws ComputationError naming the folder's manifest and every differing key
/// (manifest_differences) if the folder was not exported from the scene whose manifest
/// is `case_manifest`.
void check_run_manifest(const RunOutputs& outputs, const std::string& case_manifest,
                        const std::vector<std::string>& ignore = {});
/// LAMMPS's first "ERROR..." line of a log or screen text, "" if none.
std::string lammps_error_line(const std::string& text);

} // namespace rockshed::lammps
