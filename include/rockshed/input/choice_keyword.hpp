#pragma once
// A choice of a case file (a shape, a material, a predictor ...) and the keyword that
// stands for it in case files and reports: each choice has one table of these.
#include <optional>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace rockshed::input {

/// A choice with the keyword that stands for it in case files and reports.
template <class E> struct ChoiceKeyword {
    E value;
    std::string_view keyword;
};
/// The keyword of `v` in its table (a value missing from its table is a logic error).
template <class E> std::string_view keyword_in(const std::vector<ChoiceKeyword<E>>& table, E v) {
    for (const auto& e : table)
        if (e.value == v)
            return e.keyword;
    throw std::logic_error("a choice without its keyword");
}
/// The choice a keyword stands for in its table; nullopt for another keyword.
template <class E>
std::optional<E> choice_in(const std::vector<ChoiceKeyword<E>>& table, std::string_view keyword) {
    for (const auto& e : table)
        if (e.keyword == keyword)
            return e.value;
    return std::nullopt;
}

} // namespace rockshed::input
