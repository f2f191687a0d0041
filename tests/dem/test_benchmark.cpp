// The cushion benchmark on a small box: its figures are consistent with each other and
// with the run they describe (the timings themselves are not tested).
#include "rockshed/dem/benchmark.hpp"

#include "packing_fixtures.hpp"

#include <doctest/doctest.h>

using namespace rockshed::dem;
using doctest::Approx;

TEST_SUITE("dem/benchmark") {

    TEST_CASE("a short run of the small box: steps, discs, rates and the packing it ran") {
        BenchmarkSettings s;
        s.packing = rockshed::test::small_box();
        s.steps = 40;
        const BenchmarkResult r = run_cushion_benchmark(s);
        CHECK(r.steps == 40);
        const Packing& pk =
            rockshed::test::small_packing(); // the same parameters, the same packing
        std::size_t discs = 0;
        for (const auto& b : pk.bodies)
            discs += b.discs.size();
        CHECK(r.discs == discs);
        CHECK(r.clumps == pk.report.clumps);
        CHECK(r.packing.interior.void_ratio == pk.report.interior.void_ratio);
        REQUIRE(r.runtime_s > 0.0);
        CHECK(r.disc_steps_per_s == Approx(static_cast<double>(discs) * 40.0 / r.runtime_s));
        CHECK(r.contacts_per_step ==
              Approx(static_cast<double>(r.profile.contact_evaluations) / 40.0));
        CHECK(r.contacts_per_step > 0.0); // a settled cushion is in contact
        CHECK(r.neighbour_pairs > 0);
        CHECK(r.max_overlap_ratio < 0.5); // at rest under its own weight
    }

} // TEST_SUITE
