#include "rockshed/input/case_schema.hpp"
#include "rockshed/input/toml_reader.hpp"

#include "rockshed/core/error.hpp"

#include "temp_dir.hpp"

#include <doctest/doctest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

using rockshed::ParameterError;
using rockshed::input::case_schema;
using rockshed::input::InputError;
using rockshed::input::KeyOrigins;
using rockshed::input::Range;
using rockshed::input::TableReader;
using rockshed::input::TomlDocument;

TEST_SUITE("input/toml_reader") {

    TEST_CASE("a missing required key or table with a near miss in the table: did you mean") {
        auto doc = TomlDocument::from_string("[block]\nmas = 3.0\n[cushon]\nx = 1\n", "c.toml");
        TableReader root(doc.root(), doc.file(), "");
        auto block = root.table("block");
        CHECK_THROWS_WITH_AS(block.number("mass", "kg", Range::positive()),
                             "c.toml:2: [block] mass: missing (required key); \"mas\" here: did "
                             "you mean \"mass\"?",
                             InputError);
        CHECK_THROWS_WITH_AS(root.table("cushion"),
                             "c.toml:3: cushion: missing (required key); \"cushon\" here: did "
                             "you mean \"cushion\"?",
                             InputError);
        CHECK_THROWS_WITH_AS(root.table("impact"), "c.toml:1: impact: missing (required key)",
                             InputError);
    }

    TEST_CASE("finish: with a schema, an unknown key lists every key of the table") {
        // Keys the reader did not read are still known: the list is the schema's.
        auto doc = TomlDocument::from_string("[impact]\nheight = 3.0\nspeed = 2\n", "c.toml");
        TableReader root(doc.root(), doc.file(), "", &case_schema());
        auto impact = root.table("impact");
        CHECK(impact.number("height") == 3.0);
        CHECK_THROWS_WITH_AS(impact.finish(),
                             "c.toml:3: [impact] speed: unknown key (known keys here: height, "
                             "velocity)",
                             InputError);
    }

    TEST_CASE("a subnormal number is refused with the valid range, in every kind of read") {
        auto doc = TomlDocument::from_string(
            "[block]\nmass = 1e-320\nlight = \"1e-306 g\"\nnegative = -1e-310\n"
            "values = [1.0, 1e-315]\n",
            "s.toml");
        TableReader root(doc.root(), doc.file(), "");
        auto block = root.table("block");
        CHECK_THROWS_WITH_AS(block.number("mass", "kg", Range::positive()),
                             "s.toml:2: [block] mass: must be > 0 kg (got 1e-320, a subnormal "
                             "number: below 2.22507e-308 in magnitude)",
                             InputError);
        CHECK_THROWS_WITH_AS(block.number("light", "kg", Range::positive()),
                             doctest::Contains("[block] light: must be > 0 kg (got 1e-309, a "
                                               "subnormal number"),
                             InputError);
        CHECK_THROWS_WITH_AS(block.number("negative", "m", Range{}),
                             doctest::Contains("m (got -1e-310, a subnormal number: below"),
                             InputError);
        CHECK_THROWS_WITH_AS(
            block.number_list("values", "kg", Range::positive()),
            doctest::Contains("[block] values: item 2: must be > 0 kg (got 1e-315, "
                              "a subnormal number"),
            InputError);
    }

    TEST_CASE("a text value with a control character or NUL is refused") {
        auto doc = TomlDocument::from_string("[case]\ntitle = \"a\\nb\"\nnul = \"x\\u0000y\"\n"
                                             "bell = \"\\u0007\"\nok = \"Schüttung 1 – Fall A\"\n",
                                             "t.toml");
        TableReader root(doc.root(), doc.file(), "");
        auto c = root.table("case");
        CHECK_THROWS_WITH_AS(c.string("title"),
                             "t.toml:2: [case] title: the text holds the control character "
                             "U+000A: a text value is one line of printable characters",
                             InputError);
        CHECK_THROWS_WITH_AS(c.string("nul"), doctest::Contains("control character U+0000"),
                             InputError);
        CHECK_THROWS_WITH_AS(c.string("bell"), doctest::Contains("control character U+0007"),
                             InputError);
        CHECK(c.string("ok") == "Schüttung 1 – Fall A"); // UTF-8 is text, not control
    }

    TEST_CASE("syntax errors name the file, the line, the column and the key") {
        CHECK_THROWS_WITH_AS(TomlDocument::from_string("a = 1\nb = = 2\n", "case.toml"),
                             doctest::Contains("case.toml:2:5: b: not a value"), InputError);
    }

    TEST_CASE("a FIFO or a device as a case file is refused, not read (it would block)") {
        const auto fifo = std::filesystem::temp_directory_path() /
                          ("rockshed-test-fifo-" + std::to_string(::getpid()) + ".toml");
        std::filesystem::remove(fifo);
        REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
        CHECK_THROWS_WITH_AS(TomlDocument::from_file(fifo.string()),
                             (fifo.string() + ": file: not a regular file (a pipe or a device is "
                                              "not a case file)")
                                 .c_str(),
                             InputError);
        std::filesystem::remove(fifo);
        CHECK_THROWS_WITH_AS(TomlDocument::from_file("/dev/zero"),
                             doctest::Contains("/dev/zero: file: not a regular file"), InputError);
    }

    TEST_CASE("a case file past the bound of its size is refused before it is parsed") {
        const auto file = rockshed::test::unique_temp_dir("large") / "large.toml";
        {
            std::ofstream out(file);
            out << "a = [";
            for (int i = 0; i < 200000; ++i) // 200 000 x 8 bytes: past 1 MiB
                out << "1.00000,";
            out << "1.0]\n";
        }
        const auto t0 = std::chrono::steady_clock::now();
        CHECK_THROWS_WITH_AS(TomlDocument::from_file(file.string()),
                             doctest::Contains("more than the bound of 1048576 for a case file"),
                             InputError);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        CHECK(seconds < 0.1); // refused from its size, not after parsing
        std::filesystem::remove(file);
    }

    TEST_CASE("numbers: range, type, missing, integer accepted as float") {
        auto doc =
            TomlDocument::from_string("[block]\nmass = -3.0\nwidth = \"big\"\nn = 2\n", "c.toml");
        TableReader root(doc.root(), doc.file(), "");
        auto block = root.table("block");
        CHECK_THROWS_WITH_AS(block.number("mass", "kg", Range::positive()),
                             "c.toml:2: [block] mass: must be > 0 kg (got -3)", InputError);
        CHECK_THROWS_WITH_AS(block.number("width", "m"),
                             "c.toml:3: [block] width: \"big\": expected a number and a unit "
                             "of length (m, mm, cm, km)",
                             InputError);
        CHECK_THROWS_WITH_AS(block.number("height", "m"),
                             "c.toml:1: [block] height: missing (required key)", InputError);
        CHECK(block.number("n", "") == 2.0);
    }

    TEST_CASE("non-finite values are rejected") {
        auto doc = TomlDocument::from_string("x = inf\ny = nan\n", "c.toml");
        TableReader root(doc.root(), doc.file(), "");
        CHECK_THROWS_WITH_AS(root.number("x", "m"), doctest::Contains("must be finite"),
                             InputError);
        CHECK_THROWS_WITH_AS(root.number("y", "m"), doctest::Contains("must be finite"),
                             InputError);
    }

    TEST_CASE("unknown keys are errors, with a suggestion for typos") {
        auto doc = TomlDocument::from_string("[block]\nmass = 1.0\nmas = 2.0\n", "c.toml");
        TableReader root(doc.root(), doc.file(), "");
        auto block = root.table("block");
        CHECK(block.number("mass", "kg") == 1.0);
        CHECK_THROWS_WITH_AS(
            block.finish(),
            doctest::Contains("c.toml:3: [block] mas: unknown key; did you mean \"mass\"?"),
            InputError);
    }

    TEST_CASE("one_of lists the valid values") {
        auto doc = TomlDocument::from_string("dimension = \"4d\"\n", "c.toml");
        TableReader root(doc.root(), doc.file(), "");
        CHECK_THROWS_WITH_AS(
            root.one_of("dimension", {"2d", "3d"}),
            "c.toml:1: dimension: unknown value \"4d\"; expected one of \"2d\", \"3d\"",
            InputError);
    }

    TEST_CASE("near misses: at most two edits") {
        using rockshed::input::near_miss;
        CHECK(near_miss("mas", {"mass", "shape"}) == "mass");
        CHECK(near_miss("diamter", {"diameter", "dimension"}) == "diameter");
        CHECK(near_miss("velocty", {"height", "velocity"}) == "velocity");
        CHECK_FALSE(near_miss("speed", {"height", "velocity"}));
        CHECK_FALSE(near_miss("x", {}));
    }

    TEST_CASE("a core or dem error names the table its key came from") {
        auto doc = TomlDocument::from_string("[block]\nmass = 5.0\n[impact]\nheight = 2.0\n"
                                             "[dem.scene]\ngap = 0.1\n",
                                             "c.toml");
        TableReader root(doc.root(), doc.file(), "");
        const TableReader block = root.table("block");
        const TableReader impact = root.table("impact");
        TableReader dem = root.table("dem");
        const TableReader scene = dem.table("scene");
        KeyOrigins origins(scene);
        origins.given_in(block).taken_from("velocity", impact);
        // Given in a table: that table's line of the key.
        CHECK(std::string(origins.error(ParameterError("mass", "must be > 1 kg")).what()) ==
              "c.toml:2: [block] mass: must be > 1 kg");
        // Taken from another table under the same key: that table (its header line, as the
        // key is not written there).
        CHECK(std::string(origins.error(ParameterError("velocity", "must be > 0 m/s")).what()) ==
              "c.toml:3: [impact] velocity: must be > 0 m/s");
        // Anything else: the fallback table.
        CHECK(std::string(origins.error(ParameterError("gap", "must be < T/2")).what()) ==
              "c.toml:6: [dem.scene] gap: must be < T/2");
        CHECK_THROWS_WITH_AS(
            rockshed::input::in_tables(origins, [] { throw ParameterError("mass", "too light"); }),
            "c.toml:2: [block] mass: too light", InputError);
    }

    TEST_CASE("range descriptions") {
        CHECK(Range::positive().describe("kg") == "> 0 kg");
        CHECK(Range::closed(0, 1).describe("") == "in [0, 1]");
        CHECK(Range{0, 180, false, false}.describe("deg") == "in (0, 180) deg");
        CHECK(Range::positive().contains(1e-300));
        CHECK_FALSE(Range::positive().contains(0.0));
    }

} // TEST_SUITE
