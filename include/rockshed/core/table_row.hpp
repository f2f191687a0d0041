#pragma once
// The row of one of the program's tables found by its name: the one lookup of the field
// tables (dem::scene_field, dem::find_packing_field, lammps::scene3d_field).
#include <string_view>
#include <vector>

namespace rockshed::core {

/// The first row of `table` whose `name` member equals `name`, or nullptr.
template <class Row>
const Row* find_row(const std::vector<Row>& table, std::string_view Row::*member,
                    std::string_view name) {
    for (const Row& row : table)
        if (row.*member == name)
            return &row;
    return nullptr;
}

} // namespace rockshed::core
