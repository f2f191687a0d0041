// Output files: whole or not at all, and never a device replaced by a regular file.
#include "rockshed/io/output_file.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

using rockshed::io::finite_or_throw;
using rockshed::io::write_file_atomically;
namespace fs = std::filesystem;

namespace {
std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}
} // namespace

TEST_SUITE("io/output_file") {

TEST_CASE("a file is written, then replaced whole; no temporary is left") {
    const fs::path d = fs::temp_directory_path() / "rockshed-test-output";
    fs::remove_all(d);
    fs::create_directories(d);
    write_file_atomically((d / "a.txt").string(), "first\n");
    write_file_atomically((d / "a.txt").string(), "second\n");
    CHECK(slurp(d / "a.txt") == "second\n");
    int files = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(d)) ++files;
    CHECK(files == 1);
}

TEST_CASE("errors: a directory, or a missing folder; nothing is created") {
    const fs::path d = fs::temp_directory_path() / "rockshed-test-output";
    fs::create_directories(d);
    CHECK_THROWS_WITH_AS(write_file_atomically(d.string(), "x"), doctest::Contains("it is a directory"),
                         std::runtime_error);
    CHECK_THROWS_AS(write_file_atomically((d / "no" / "such" / "b.txt").string(), "x"), std::runtime_error);
    CHECK_FALSE(fs::exists(d / "no"));
}

TEST_CASE("/dev/null stays a device") {
    write_file_atomically("/dev/null", "discarded\n");
    CHECK(fs::is_character_file("/dev/null"));
}

TEST_CASE("non-finite numbers are refused") {
    CHECK(finite_or_throw(1.5, "x") == 1.5);
    CHECK_THROWS_WITH_AS(finite_or_throw(std::numeric_limits<double>::quiet_NaN(), "peak force"),
                         doctest::Contains("peak force is not finite"), std::runtime_error);
}

} // TEST_SUITE
