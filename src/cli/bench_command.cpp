#include "commands.hpp"

namespace rockshed::cli {

// Placeholder: the subcommand lands with its issue.
void setup_bench(CLI::App&) {}

} // namespace rockshed::cli
