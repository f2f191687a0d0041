#include "rockshed/io/cushion_sources.hpp"

// Placeholder until issue 3 lands: both forms are reported as not supported yet.
namespace rockshed::io {

WaveSpeedSource read_wave_speed_regression(TableReader& table, const std::string&) {
    throw table.error("", "wave speed from a regression is not available in this build");
}

core::DesignInputs read_design_inputs(TableReader& table) {
    throw table.error("", "design-formula inputs are not available in this build");
}

} // namespace rockshed::io
