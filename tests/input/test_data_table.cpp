#include "rockshed/input/data_table.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <string>

using namespace rockshed::input;

namespace {
const std::string table2 = std::string(ROCKSHED_SOURCE_DIR) + "/data/seed_paper_table2.csv";
}

TEST_SUITE("input/data_table") {

    TEST_CASE("the bundled Table 2 reads as printed") {
        const DataTable t = DataTable::read(table2);
        CHECK(t.size() == 12);
        CHECK(t.columns().size() == 10);
        CHECK(t.text(0, t.column("specimen")) == "S-m2-h2");
        CHECK(t.number(3, t.column("mass_kg")) == 10000.0); // printed "10,000"
        CHECK(t.number(9, t.column("Dr_percent")) == 77.1);
        CHECK(t.number(11, t.column("modified_wave_speed_m_s")) == 343.0);
        CHECK(t.line(0) == 2);
        CHECK(materials(t) == std::vector<std::string>{"Sand", "Gravel"});
        CHECK(has_material(t, "GRAVEL"));
        CHECK_FALSE(has_material(t, "clay"));
    }

    TEST_CASE("select_points: one material, case-insensitive, in file order") {
        const DataTable t = DataTable::read(table2);
        const WaveSpeedPoints p = select_points(t, "sand", DensityPredictor::Dc);
        CHECK(p.material == "Sand");
        CHECK(p.density == std::vector<double>{89.1, 85.8, 95.8, 88.2, 94.9, 88.2});
        CHECK(p.wave_speed == std::vector<double>{180, 106, 214, 129, 237, 150});
        CHECK(p.lines == std::vector<int>{2, 3, 4, 5, 6, 7});
        CHECK(p.specimens.front() == "S-m2-h2");
    }

    TEST_CASE("quoted cells, comments and blank lines") {
        const DataTable t = DataTable::parse(
            "# comment\nname,value\n\n\"a, b\",1.5\n\"say \"\"hi\"\"\", 2\n", "q.csv");
        CHECK(t.size() == 2);
        CHECK(t.text(0, 0) == "a, b");
        CHECK(t.text(1, 0) == "say \"hi\"");
        CHECK(t.number(1, 1) == 2.0);
        CHECK(t.line(1) == 5);
        // A spreadsheet's UTF-8 byte-order mark is not part of the first column's name.
        const DataTable bom = DataTable::parse("\xEF\xBB\xBFmaterial,x\r\nsand,1\r\n", "bom.csv");
        CHECK(bom.columns().front() == "material");
        CHECK(bom.text(0, 0) == "sand");
    }

    TEST_CASE("a missing column names the header line and the column to rename") {
        // The column named without its unit suffix, below a comment: the header's line.
        const DataTable units =
            DataTable::parse("# Table 2\nmaterial,Dr,Vs\nsand,50,120\n", "u.csv");
        CHECK_THROWS_WITH_AS(units.column("Dr_percent"),
                             "u.csv:2: header: no column \"Dr_percent\"; rename the column \"Dr\" "
                             "to \"Dr_percent\": the unit is part of the name (the columns are "
                             "\"material\", \"Dr\", \"Vs\")",
                             InputError);
        // A misspelt column: its near miss.
        const DataTable typo = DataTable::parse("material,Dr_precent\nsand,50\n", "t.csv");
        CHECK_THROWS_WITH_AS(typo.column("Dr_percent"),
                             "t.csv:1: header: no column \"Dr_percent\"; rename the column "
                             "\"Dr_precent\" to \"Dr_percent\" (the columns are \"material\", "
                             "\"Dr_precent\")",
                             InputError);
    }

    TEST_CASE("bad data: file, line and column in every message") {
        const DataTable t = DataTable::parse(
            "material,Dr_percent,wave_speed_m_s\nsand,abc,100\nsand,,100\nsand,1e999,3\n",
            "bad.csv");
        CHECK_THROWS_WITH_AS(t.number(0, 1),
                             "bad.csv:2: column Dr_percent: expected a number, got \"abc\"",
                             InputError);
        CHECK_THROWS_WITH_AS(t.number(1, 1),
                             "bad.csv:3: column Dr_percent: expected a number, got \"\"",
                             InputError);
        CHECK_THROWS_AS(t.number(2, 1), InputError); // out of range of a double
        CHECK_THROWS_WITH_AS(select_points(t, "sand", DensityPredictor::Dr),
                             "bad.csv:2: column Dr_percent: expected a number, got \"abc\"",
                             InputError);
        CHECK_THROWS_WITH_AS(DataTable::parse("a,b\n1,2,3\n", "n.csv"),
                             "n.csv:2: row: 3 cells, the header (line 1) has 2 columns (a, b): "
                             "give every column a cell (an empty one for none)",
                             InputError);
        CHECK_THROWS_WITH_AS(DataTable::parse("a,\"b\n", "u.csv"),
                             "u.csv:1: row: unterminated quoted cell", InputError);
        CHECK_THROWS_WITH_AS(DataTable::parse("a,a\n1,2\n", "r.csv"),
                             "r.csv:1: a: column name repeated in the header", InputError);
        CHECK_THROWS_WITH_AS(DataTable::parse("", "e.csv"),
                             "e.csv: header: no header row (the file is empty)", InputError);
        CHECK_THROWS_WITH_AS(DataTable::parse("a,b\n", "h.csv"),
                             "h.csv:1: rows: the file has a header but no data rows", InputError);
        CHECK_THROWS_WITH_AS(DataTable::read("/dev/zero"),
                             doctest::Contains("/dev/zero: file: not a regular file"),
                             InputError); // would never end
        CHECK_THROWS_WITH_AS(DataTable::read("/nonexistent/x.csv"),
                             "/nonexistent/x.csv: file: cannot open the data file", InputError);
        CHECK_THROWS_WITH_AS(t.column("Dc_percent"),
                             "bad.csv:1: header: no column \"Dc_percent\" (the columns are "
                             "\"material\", \"Dr_percent\", \"wave_speed_m_s\")",
                             InputError);
    }

    TEST_CASE("bad data: unknown material, fewer than 3 points, constant predictor") {
        const DataTable t = DataTable::parse("material,Dr_percent,wave_speed_m_s\n"
                                             "sand,10,100\nsand,20,120\n"
                                             "gravel,50,300\ngravel,50,320\ngravel,50,310\n",
                                             "few.csv");
        CHECK_THROWS_WITH_AS(
            select_points(t, "clay", DensityPredictor::Dr),
            "few.csv: data: unknown material \"clay\"; the file has \"sand\", \"gravel\"",
            InputError);
        CHECK_THROWS_WITH_AS(fit_points(select_points(t, "sand", DensityPredictor::Dr)),
                             "few.csv: material \"sand\", predictor Dr: a line needs at least 3 "
                             "points for its residual "
                             "error and prediction interval (got 2)",
                             InputError);
        CHECK_THROWS_WITH_AS(fit_points(select_points(t, "gravel", DensityPredictor::Dr)),
                             "few.csv: material \"gravel\", predictor Dr: the predictor is "
                             "constant (every point has 50): "
                             "the slope is undetermined",
                             InputError);
    }

    TEST_CASE("nonsense rows are refused naming the row, not fitted") {
        const DataTable t = DataTable::parse("material,Dr_percent,Dc_percent,wave_speed_m_s\n"
                                             "sand,40,90,100\nsand,50,250,120\nsand,60,95,130\n"
                                             "silt,40,90,100\nsilt,50,92,-120\nsilt,60,95,130\n",
                                             "nonsense.csv");
        CHECK(select_points(t, "sand", DensityPredictor::Dr).density.size() == 3); // Dc not read
        CHECK_THROWS_WITH_AS(
            select_points(t, "sand", DensityPredictor::Dc),
            "nonsense.csv:3: column Dc_percent: 250 % is not a degree of compaction Dc: "
            "expected 0 to 200 %",
            InputError);
        CHECK_THROWS_WITH_AS(select_points(t, "silt", DensityPredictor::Dr),
                             "nonsense.csv:6: column wave_speed_m_s: -120 m/s is not a stress-wave "
                             "velocity: expected > 0 and <= 10000 m/s",
                             InputError);
    }

    TEST_CASE("a table of more rows than the bound is refused, naming the line") {
        std::string text = "material,Dr_percent,wave_speed_m_s\n";
        for (std::size_t i = 0; i < rockshed::input::max_data_rows; ++i)
            text += "sand,50,100\n";
        CHECK(DataTable::parse(text, "big.csv").size() == rockshed::input::max_data_rows);
        text += "sand,50,100\n";
        CHECK_THROWS_WITH_AS(
            DataTable::parse(text, "big.csv"),
            "big.csv:100002: rows: more than 100000 data rows, the bound of a data table",
            InputError);
    }

    TEST_CASE("a cell with a control character is refused naming line and cell") {
        CHECK_THROWS_WITH_AS(
            DataTable::parse("material,Dr_percent,wave_speed_m_s\nsa\x1b[2Jnd,50,100\n", "c.csv"),
            "c.csv:2: cell 1: holds the control character U+001B: a cell is printable text",
            InputError);
        CHECK_THROWS_WITH_AS(
            DataTable::parse(std::string("a,b\n1,x\0y\n", 10), "z.csv"),
            "z.csv:2: cell 2: holds the control character U+0000: a cell is printable text",
            InputError);
        CHECK(DataTable::parse("material,x\n\"Sand, fein\",1\r\n", "ok.csv").text(0, 0) ==
              "Sand, fein");
    }

    TEST_CASE("predictor keywords") {
        CHECK(parse_density_predictor("Dc") == DensityPredictor::Dc);
        // One table: each predictor's keyword parses back to it; the CLI's list is the table's.
        const auto& table = rockshed::input::density_predictor_table();
        REQUIRE(table.size() == 2);
        for (const auto& e : table) {
            CHECK(keyword(e.value) == e.keyword);
            CHECK(parse_density_predictor(std::string(e.keyword)) == e.value);
        }
        CHECK(rockshed::input::density_predictor_keywords() ==
              std::vector<std::string>{"Dr", "Dc"});
        CHECK(keyword(DensityPredictor::Dr) == "Dr");
        CHECK(column_name(DensityPredictor::Dr) == "Dr_percent");
        CHECK_THROWS_WITH_AS(parse_density_predictor("e"),
                             "unknown predictor \"e\"; expected \"Dr\" or \"Dc\"",
                             std::invalid_argument);
    }

} // TEST_SUITE
