#pragma once
// The one check of every numeric command-line option: the whole text is a number of the
// option's kind, finite (no NaN, no inf), inside the option's valid range and inside its
// type's range (never clamped), and decimal: a leading zero is not octal ("010" is ten)
// and hexadecimal is refused. The message names the range and the text given; CLI11
// puts the option's name in front of it.
#include <CLI/CLI.hpp>

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>
#include <system_error>
#include <type_traits>

namespace rockshed::cli {

/// An integer option in [lo, hi]; "1e3", "2.5", "nan", "0x10" and numbers past the type are
/// refused. Given with ->transform (->check gets a copy of the text): the text is
/// rewritten in plain decimal, so that CLI11's conversion (which reads a leading 0 as
/// octal) gets the value checked here.
template <class T> CLI::Validator integer_in(T lo, T hi) {
    static_assert(std::is_integral_v<T>);
    return CLI::Validator(
        [lo, hi](std::string& text) -> std::string {
            const char* first = text.data() + (text.size() > 1 && text[0] == '+' ? 1 : 0);
            const char* last = text.data() + text.size();
            T value{};
            const auto r = std::from_chars(first, last, value);
            if (first == last || r.ptr != last || r.ec == std::errc::invalid_argument)
                return fmt::format("must be a whole number from {} to {}, got {}", lo, hi, text);
            if (r.ec == std::errc::result_out_of_range || value < lo || value > hi)
                return fmt::format("{} is out of range: a whole number from {} to {}", text, lo,
                                   hi);
            text = fmt::format("{}", value); // "010" -> "10": decimal, never octal
            return "";
        },
        fmt::format("INT in [{}, {}]", lo, hi));
}

/// A real option, finite, > lo (or >= lo if `lo_included`) and <= hi, in `unit`.
inline CLI::Validator number_in(double lo, double hi, bool lo_included, const char* unit) {
    const std::string range = fmt::format("{} {:g} and <= {:g}{}{}", lo_included ? ">=" : ">", lo,
                                          hi, *unit != '\0' ? " " : "", unit);
    return CLI::Validator(
        [lo, hi, lo_included, range](std::string& text) -> std::string {
            char* end = nullptr;
            const double value = std::strtod(text.c_str(), &end);
            const bool hexadecimal = text.find_first_of("xX") != std::string::npos;
            if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value) ||
                hexadecimal)
                return fmt::format("must be a finite number {}, got {}", range, text);
            if (value < lo || (value == lo && !lo_included) || value > hi)
                return fmt::format("{} is out of range: {}", text, range);
            return "";
        },
        fmt::format("NUMBER {}", range));
}

} // namespace rockshed::cli
