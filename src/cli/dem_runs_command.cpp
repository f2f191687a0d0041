#include "commands.hpp"

namespace rockshed::cli {

// Placeholder: `dem impact` and `dem calibrate` land with issue 5. They are added to
// the `dem` subcommand that setup_dem() created (app.get_subcommand("dem")).
void setup_dem_runs(CLI::App&) {}

} // namespace rockshed::cli
