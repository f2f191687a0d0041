#pragma once
// The warnings of a posture envelope's postures that do not govern: every command runs
// the governing posture and reports its warnings as its own; the others' would be lost
// with their runs (docs/model.md, "Block postures").
#include "rockshed/core/postures.hpp"

#include <string>
#include <vector>

namespace rockshed::studies {

/// Every warning of each posture of `envelope` but the governing one, in the table's
/// order, each labelled by its posture, equivalent shape and model: "posture corner
/// (cone, D = 2.068 m), not governing, the finite cushion: finite cushion extrapolated:
/// D/T = ..."; a posture's first wave's, then its load on the slab's, then its finite
/// cushion's. A text the governing posture's same model gives word for word (the 3D
/// transmitted force's plausibility note) is not repeated: the report has it already.
std::vector<std::string> other_posture_warnings(const core::PostureEnvelope& envelope);

} // namespace rockshed::studies
