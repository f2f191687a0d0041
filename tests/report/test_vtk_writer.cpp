// DEM particle snapshots as VTK XML UnstructuredGrid (.vtu): one vertex cell per disc,
// the point data in SI, and no non-finite value in a file.
#include "rockshed/report/vtk_writer.hpp"

#include <doctest/doctest.h>

#include <limits>
#include <stdexcept>
#include <string>

using rockshed::dem::ParticleSnapshot;
using rockshed::report::vtk_unstructured_grid;

namespace {

ParticleSnapshot two_discs() {
    ParticleSnapshot s;
    s.time = 0.0125;
    s.x = {0.5, -1.25};
    s.y = {0.02, 0.75};
    s.radius = {0.01, 0.02};
    s.vx = {0.0, 3.5};
    s.vy = {-1.5, 0.0};
    s.body = {0, 7};
    s.kind = {0, 1};
    s.sxx = {-1000.0, 0.0};
    s.syy = {-2000.0, 0.0};
    s.sxy = {50.0, 0.0};
    s.mean_stress = {-1500.0, 0.0};
    return s;
}

/// The text of the DataArray named `name` (between its opening tag and </DataArray>).
std::string data_array(const std::string& vtu, const std::string& name) {
    const std::size_t tag = vtu.find("Name=\"" + name + "\"");
    REQUIRE(tag != std::string::npos);
    const std::size_t begin = vtu.find('>', tag) + 1;
    return vtu.substr(begin, vtu.find("</DataArray>", begin) - begin);
}

bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

} // namespace

TEST_SUITE("report/vtk_writer") {

    TEST_CASE("two discs: two points, two vertex cells, the point data in order") {
        const std::string vtu = vtk_unstructured_grid(two_discs());
        CHECK(vtu.rfind("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\"", 0) == 0);
        CHECK(has(vtu, "<Piece NumberOfPoints=\"2\" NumberOfCells=\"2\">"));
        CHECK(has(vtu, "t = 0.0125 s"));
        CHECK(has(vtu, "format=\"ascii\">\n0.5 0.02 0\n-1.25 0.75 0\n</DataArray>\n</Points>"));
        CHECK(data_array(vtu, "connectivity") == "\n0\n1\n");
        CHECK(data_array(vtu, "offsets") == "\n1\n2\n");
        CHECK(data_array(vtu, "types") == "\n1\n1\n"); // VTK_VERTEX
        CHECK(data_array(vtu, "radius") == "\n0.01\n0.02\n");
        CHECK(data_array(vtu, "velocity") == "\n0 -1.5 0\n3.5 0 0\n");
        CHECK(data_array(vtu, "stress") == "\n-1000 -2000 50\n0 0 0\n");
        CHECK(data_array(vtu, "mean_stress") == "\n-1500\n0\n");
        CHECK(data_array(vtu, "body") == "\n0\n7\n");
        CHECK(data_array(vtu, "kind") == "\n0\n1\n");
        CHECK(vtu.substr(vtu.size() - 11) == "</VTKFile>\n");
    }

    TEST_CASE("an empty snapshot is a valid file with no points") {
        const std::string vtu = vtk_unstructured_grid(ParticleSnapshot{});
        CHECK(has(vtu, "<Piece NumberOfPoints=\"0\" NumberOfCells=\"0\">"));
        CHECK(data_array(vtu, "radius") == "\n");
    }

    TEST_CASE("a non-finite value is refused by name, never written") {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        ParticleSnapshot s = two_discs();
        s.radius[1] = nan;
        CHECK_THROWS_WITH_AS(vtk_unstructured_grid(s), doctest::Contains("radius is not finite"),
                             std::runtime_error);
        s = two_discs();
        s.y[0] = std::numeric_limits<double>::infinity();
        CHECK_THROWS_WITH_AS(vtk_unstructured_grid(s), doctest::Contains("y is not finite"),
                             std::runtime_error);
        s = two_discs();
        s.sxy[1] = nan;
        CHECK_THROWS_WITH_AS(vtk_unstructured_grid(s), doctest::Contains("stress is not finite"),
                             std::runtime_error);
    }

} // TEST_SUITE
