#include "rockshed/dem/packing.hpp"
#include <fmt/core.h>
#include <cstdlib>
using namespace rockshed::dem;
int main(int argc, char** argv) {
    PackingParams p;
    if (argc > 1) p.deposition_friction_coefficient = std::atof(argv[1]);
    if (argc > 2) p.time_step = std::atof(argv[2]);
    Packing pk = generate_packing(p, [](const PackingProgress& g) {
        fmt::print(stderr, "{} t={:.2f} v={:.3f} n={}\n", g.phase, g.time, g.max_speed, g.clumps);
    });
    const auto& r = pk.report;
    fmt::print("clumps {} discs {} e_int {:.4f} rho_int {:.1f} e_box {:.4f} surf {:.4f} dep {:.2f} {} set {:.2f} {} ovl {:.3f} runtime {:.2f}\n",
               r.clumps, r.discs, r.interior.void_ratio, r.interior.dry_density, r.box.void_ratio,
               r.surface_height, r.deposition_time, r.deposition_at_rest, r.settle_time, r.settled_at_rest,
               r.max_overlap_ratio, r.runtime_s);
}
