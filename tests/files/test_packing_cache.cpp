// Packing files and the packing cache: files written whole, entries keyed by their
// parameters, damaged or old-format entries generated again.
#include "rockshed/files/packing_cache.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/files/output_file.hpp"

#include "temp_dir.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace rockshed;
namespace fs = std::filesystem;

namespace {

// A tiny box (W = 0.3 m, T = 0.1 m, a dozen clumps): generation takes milliseconds.
dem::PackingParams tiny_box(std::uint64_t seed) {
    dem::PackingParams p;
    p.width = 0.3;
    p.thickness = 0.1;
    p.interior_margin = 0.02;
    p.seed = seed;
    return p;
}

fs::path temp_dir(const char* name) {
    return rockshed::test::unique_temp_dir(name);
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The text without its wall-clock line (runtime_s differs from generation to generation).
std::string without_runtime(const std::string& text) {
    std::istringstream in(text);
    std::string out;
    for (std::string line; std::getline(in, line);)
        if (line.rfind("report runtime_s", 0) != 0)
            out += line + "\n";
    return out;
}

void overwrite(const std::string& path, const std::string& text) {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f << text;
}

} // namespace

TEST_SUITE("files/packing_cache") {
    TEST_CASE("save writes dem's text whole, load reads it back") {
        const fs::path d = temp_dir("packing-file");
        const dem::Packing pk = dem::generate_packing(tiny_box(1));
        const std::string path = (d / "p.txt").string();
        files::save_packing(pk, path);
        CHECK(slurp(path) == dem::packing_to_text(pk));
        const dem::Packing back = files::load_packing(path);
        CHECK(dem::packing_to_text(back) == dem::packing_to_text(pk));
        int files = 0; // no temporary left beside it
        for ([[maybe_unused]] const auto& e : fs::directory_iterator(d))
            ++files;
        CHECK(files == 1);
        files::save_packing(pk, "/dev/null"); // a device is written in place, never replaced
        CHECK_FALSE(fs::is_regular_file("/dev/null"));
        fs::remove_all(d);
    }

    TEST_CASE("load names the path: missing file, directory, malformed line") {
        const fs::path d = temp_dir("packing-bad");
        CHECK_THROWS_WITH_AS(files::load_packing((d / "missing.txt").string()),
                             doctest::Contains("cannot read packing file"), ComputationError);
        CHECK_THROWS_WITH_AS(files::load_packing(d.string()),
                             doctest::Contains("not a regular file"), ComputationError);
        const std::string path = (d / "bad.txt").string();
        overwrite(path, "something else\n");
        const std::string message =
            path + ":1: packing file: expected 'rockshed-dem-packing', found 'something'";
        CHECK_THROWS_WITH_AS(files::load_packing(path), message.c_str(), ComputationError);
        fs::remove_all(d);
    }

    TEST_CASE("the cache reuses a packing keyed by its parameters") {
        const fs::path d = temp_dir("packing-cache");
        const dem::PackingParams p = tiny_box(5);
        const files::CachedPacking first = files::load_or_generate_packing(p, d.string());
        CHECK_FALSE(first.from_cache);
        CHECK(first.path == files::packing_cache_path(d.string(), p));
        CHECK(first.path.find(dem::packing_key(p)) != std::string::npos);
        CHECK(fs::exists(first.path));
        const files::CachedPacking second = files::load_or_generate_packing(p, d.string());
        CHECK(second.from_cache);
        CHECK(dem::packing_to_text(second.packing) == dem::packing_to_text(first.packing));
        // Another seed is another entry.
        CHECK(files::packing_cache_path(d.string(), tiny_box(6)) != first.path);
        // The entry read is an input of this process: it may not be replaced...
        CHECK_THROWS_AS(files::save_packing(first.packing, first.path), files::OutputIsInput);
        // ...until the inputs are forgotten (one process is one command; a later test's
        // file may get the removed entry's inode).
        files::clear_registered_inputs();
        fs::remove_all(d);
    }

    TEST_CASE("damaged and old-format cache entries are generated again, never misread") {
        const fs::path d = temp_dir("packing-stale");
        const dem::PackingParams p = tiny_box(7);
        const files::CachedPacking first = files::load_or_generate_packing(p, d.string());
        const std::string good = without_runtime(slurp(first.path));
        overwrite(first.path, "rockshed-dem-packing 2\ntruncated");
        const files::CachedPacking truncated = files::load_or_generate_packing(p, d.string());
        CHECK_FALSE(truncated.from_cache);
        CHECK(without_runtime(slurp(first.path)) == good);
        // Format 1 had no boundary roles: an entry of that version is replaced.
        std::string old = good;
        old.replace(0, old.find('\n'), "rockshed-dem-packing 1");
        overwrite(first.path, old);
        const files::CachedPacking again = files::load_or_generate_packing(p, d.string());
        CHECK_FALSE(again.from_cache);
        CHECK(without_runtime(slurp(first.path)) == good);
        fs::remove_all(d);
    }

    TEST_CASE("a packing that never settled is refused and not cached") {
        const fs::path d = temp_dir("rockshed-test-packing-unsettled");
        dem::PackingParams p = tiny_box(3);
        p.max_deposition_time = 0.01;
        p.max_settle_time = 0.01;
        CHECK_THROWS_WITH_AS(files::load_or_generate_packing(p, d.string()),
                             doctest::Contains("the cushion never settled"), ComputationError);
        CHECK((!fs::exists(d) || fs::is_empty(d)));
        fs::remove_all(d);
    }

    TEST_CASE("without a cache folder the packing is generated, nothing written") {
        const files::CachedPacking c = files::load_or_generate_packing(tiny_box(1), "");
        CHECK_FALSE(c.from_cache);
        CHECK(c.path.empty());
        CHECK(c.packing.report.clumps > 5);
    }
}
