#include "commands.hpp"

namespace rockshed::cli {

// Placeholder: the subcommand lands with its issue.
void setup_report(CLI::App&) {}

} // namespace rockshed::cli
