// The finite cushion's reaches_slab bound against the 3D DEM (LAMMPS): the scenes of
// docs/slab3d/strike/ that the model labels reaches_slab, their DEM results recorded in
// docs/slab3d/strike/dem_results.csv (each row names its case file, the LAMMPS run and the
// commit it was exported from). The bound F_b = F_0 + M v_r²/h_c + 2 M g must be at least
// the DEM's block force F_f and its slab load F_t over static on every one of them.
#include "rockshed/core/finite_cushion.hpp"

#include "reference_data.hpp"
#include "rockshed/core/impact_model.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <string>
#include <vector>

using namespace rockshed;

namespace {

const char* const strike_results = "docs/slab3d/strike/dem_results.csv";

/// The case file's block and cushion, as `rockshed impact` reads them (3D, gravity on).
core::ImpactModel strike_model(const test::ReferenceRow& row) {
    core::ImpactModel m;
    const std::string shape = row.text("shape");
    const double D = row.number("diameter_m");
    if (shape == "flat")
        m.block.profile = core::BlockProfile::flat(D);
    else if (shape == "cap")
        m.block.profile = core::BlockProfile::capped_cylinder(D, row.number("cap_radius_m"),
                                                              row.number("cap_height_m"));
    else
        throw std::runtime_error(row.where() + ": shape \"" + shape + "\" is not flat or cap");
    m.block.dimension = core::Dimension::Axisymmetric3D;
    m.mass = row.number("mass_kg");
    m.impact_velocity = row.number("velocity_m_s");
    m.density = row.number("density_kg_m3");
    m.wave_speed = row.number("wave_speed_m_s");
    m.thickness = row.number("thickness_m");
    return m;
}

core::FiniteCushionResult model_of(const core::ImpactModel& m) {
    const core::ImpactSummary first_wave = core::simulate_impact(m, core::SolverSettings{}).summary;
    return core::finite_cushion(m, first_wave);
}

} // namespace

TEST_SUITE("core/finite_cushion") {
    TEST_CASE("reaches_slab: the bound is at least the 3D DEM's F_f and F_t on the strike scenes") {
        const std::vector<test::ReferenceRow> rows = test::read_reference(strike_results);
        REQUIRE(rows.size() == 5);
        int entry_force_short = 0; // scenes where F_0 alone would not bound the DEM
        for (const test::ReferenceRow& row : rows) {
            CAPTURE(row.where());
            const core::ImpactModel m = strike_model(row);
            const core::FiniteCushionResult r = model_of(m);
            const double Ff_dem = row.number("dem_peak_block_force_N");
            const double Ft_dem = row.number("dem_peak_transmitted_over_static_N");
            // the scenes were chosen so: the model labels them reaches_slab
            REQUIRE(r.regime == core::CushionRegime::ReachesSlab);
            // F_b from the run's entry into h_c (docs/model.md, reaches_slab_bound)
            const double F_b = core::reaches_slab_bound(m.mass, r.entry_velocity, r.entry_force,
                                                        r.compacted_thickness, m.g);
            CHECK(r.peak_block_force >= F_b); // the reported peaks are at least the bound
            CHECK(r.peak_transmitted_force >= F_b);
            CHECK(F_b >= Ff_dem);
            CHECK(F_b >= Ft_dem);
            if (r.entry_force < std::max(Ff_dem, Ft_dem))
                ++entry_force_short;
        }
        // The check above can fail: the entry force alone (without the remaining momentum's
        // M v_r²/h_c) falls short of the DEM on at least one scene.
        CHECK(entry_force_short >= 1);
    }
}
