#include "rockshed/studies/posture_warnings.hpp"

#include "rockshed/core/finite_cushion.hpp"
#include "rockshed/core/postures.hpp"
#include "rockshed/core/units.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <string>

using namespace rockshed;

namespace {

// A natural block of V = 1 m³ (a = 1 m: D = 1.241 m sphere, 1.128 m flat face, 1.286 m
// corner) at 20 m/s onto T of the example's gravel.
core::PostureEnvelope block_on(double thickness) {
    core::ImpactModel m;
    m.mass = 2700.0;
    m.impact_velocity = 20.0;
    m.density = 1700.0;
    m.wave_speed = 350.0;
    m.thickness = thickness;
    m.block.dimension = core::Dimension::Axisymmetric3D;
    return core::evaluate_envelope(m, 2700.0, core::SolverSettings{}, {},
                                   core::FiniteCushionSettings{});
}

} // namespace

TEST_SUITE("studies/posture_warnings") {
    TEST_CASE("every warning of the postures that do not govern, labelled, and none of the "
              "governing posture's") {
        // T = 2.5 m: the flat face governs; the sphere's D/T = (6/π)^(1/3)/2.5 = 0.4963 is
        // below the validated 0.5 (both slab models warn), the corner's pulse ratio is
        // above the transmitted force's 1.7.
        const core::PostureEnvelope env = block_on(2.5);
        REQUIRE(env.governing_posture().posture == core::Posture::FlatFace);
        REQUIRE(env.postures[0].posture == core::Posture::Sphere);
        CHECK(env.postures[0].shape.diameter / 2.5 ==
              doctest::Approx(std::cbrt(6.0 / units::pi) / 2.5).epsilon(1e-12));
        const std::vector<std::string> w = studies::other_posture_warnings(env);
        REQUIRE(w.size() == 3);
        CHECK(w[0] == "posture sphere (hemisphere, D = 1.241 m), not governing, the "
                      "transmitted-force model: transmitted force extrapolated: D/T = 0.4963 is "
                      "outside the calibrated range [0.5, 4] (docs/slab-load.md)");
        CHECK(w[1] == "posture sphere (hemisphere, D = 1.241 m), not governing, the finite "
                      "cushion: finite cushion extrapolated: D/T = 0.4963 is outside [0.5, 4]");
        CHECK(w[2].rfind("posture corner (cone, D = 1.286 m), not governing, the "
                         "transmitted-force model: transmitted force extrapolated: the pulse "
                         "ratio Pi = ",
                         0) == 0);
        // The governing posture's own (D/T = 0.4514, a short pulse) are the run's, not these;
        // the 3D plausibility note every posture gives is the governing posture's too.
        const std::vector<std::string>& governing = env.governing_posture().finite->warnings;
        CHECK(governing.size() == 2);
        for (const std::string& x : w) {
            CHECK(x.find("flat-face") == std::string::npos);
            CHECK(x.find("3D transmitted force: the axisymmetric form") == std::string::npos);
        }
    }

    TEST_CASE("postures without warnings of their own give none") {
        // T = 0 m: no slab models; the first waves warn of nothing.
        CHECK(studies::other_posture_warnings(block_on(0.0)).empty());
    }
}
