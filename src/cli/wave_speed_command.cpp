#include "commands.hpp"

namespace rockshed::cli {

// Placeholder: the subcommand lands with its issue.
void setup_wave_speed(CLI::App&) {}

} // namespace rockshed::cli
