#include "rockshed/dem/probes.hpp"

#include "rockshed/core/units.hpp"

#include <doctest/doctest.h>

using namespace rockshed;
using namespace rockshed::dem;
using doctest::Approx;

TEST_SUITE("dem/probes") {
    TEST_CASE("particle and cell stress of a disc squeezed between two fixed discs (closed form)") {
        WorldSettings ws;
        ws.gravity_y = 0.0;
        World w(ws);
        const double r = 0.01, delta = 1e-4;
        const double gap = 2.0 * r - delta; // centre distance
        BodyDef left, mid, right;
        left.discs = {{-gap, 0.0, r}};
        left.motion = Motion::Fixed;
        mid.discs = {{0.0, 0.0, r}};
        right.discs = {{gap, 0.0, r}};
        right.motion = Motion::Fixed;
        w.add_body(left);
        const std::uint32_t m = w.add_body(mid);
        w.add_body(right);
        w.step(); // symmetric: the middle disc stays put, the springs hold k δ
        const ParticleStresses s = particle_stresses(w);
        const double f = ws.material.normal_stiffness * delta;
        const double a = r - 0.5 * delta; // contact point on the line of centres
        const double V = units::pi * r * r;
        // σxx = −(1/V) Σ x F = −(1/V) [a (−f) + (−a) f] = 2 a f / V (compression positive).
        CHECK(s.sxx[m] == Approx(2.0 * a * f / V).epsilon(1e-9));
        CHECK(s.syy[m] == Approx(0.0).scale(1.0));
        CHECK(mean_principal_stress(s.sxx[m], s.syy[m]) == Approx(a * f / V).epsilon(1e-9));
        // A cell holding the whole disc: σ_cell = σ_p V_p / V_cell (seed paper Sect. 2.3).
        const CellStress c = cell_stress(w, s, -0.05, 0.05, -0.05, 0.05);
        CHECK(c.solid_area == Approx(V).epsilon(1e-9));
        CHECK(c.sxx == Approx(s.sxx[m] * V / 0.01).epsilon(1e-9));
        // Half the cell: half the disc's area and stress.
        const CellStress h = cell_stress(w, s, 0.0, 0.05, -0.05, 0.05);
        CHECK(h.solid_area == Approx(0.5 * V).epsilon(1e-9));
    }
}
