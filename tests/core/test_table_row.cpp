// The one lookup of a table's row by its name (core/table_row.hpp), on a hand-made table.
#include "rockshed/core/table_row.hpp"

#include <doctest/doctest.h>

#include <string_view>
#include <vector>

namespace {

struct Row {
    std::string_view name;
    std::string_view other;
    int value = 0;
};

} // namespace

TEST_SUITE("core/table_row") {
    TEST_CASE("find_row: the first row of that name by the member asked, nullptr for none") {
        const std::vector<Row> table{{"a", "x", 1}, {"b", "a", 2}, {"b", "y", 3}};
        const Row* b = rockshed::core::find_row(table, &Row::name, "b");
        REQUIRE(b != nullptr);
        CHECK(b->value == 2); // the first of two
        CHECK(b == &table[1]);
        // By another member: "a" is row 1's other, not row 0's name.
        const Row* a = rockshed::core::find_row(table, &Row::other, "a");
        REQUIRE(a != nullptr);
        CHECK(a->value == 2);
        CHECK(rockshed::core::find_row(table, &Row::name, "c") == nullptr);
        CHECK(rockshed::core::find_row(table, &Row::name, "") == nullptr);
        CHECK(rockshed::core::find_row(std::vector<Row>{}, &Row::name, "a") == nullptr);
    }
}
