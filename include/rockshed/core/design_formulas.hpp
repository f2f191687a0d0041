#pragma once
// Design formulas of practice (issue 3): placeholder until that issue lands.
namespace rockshed::core {
/// Inputs of the design formulas, read from [codes] (issue 3).
struct DesignInputs {};
} // namespace rockshed::core
