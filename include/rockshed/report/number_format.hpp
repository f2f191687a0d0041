#pragma once
// The one number-to-text conversion of the I/O layer. A report shows a number with a
// fixed count of decimals (or significant digits) in its display unit, and writes SI
// values in CSV and JSON in the shortest text that reads back to the same double.
// NaN and infinity never reach a report: the report functions throw, naming the
// quantity. Messages use format_significant, which also prints a non-finite number
// (an error may be about one).
#include <string>
#include <string_view>

namespace rockshed::report {

/// How a displayed number is rounded.
struct Precision {
    enum class Style {
        Fixed,       ///< `digits` decimals: 3707.3
        Significant, ///< `digits` significant digits, as %g: 0.05, 2e+07
        Scientific,  ///< `digits` decimals of the mantissa: 1.25e-04
    };
    Style style = Style::Fixed;
    int digits = 3;

    static constexpr Precision fixed(int decimals) { return {Style::Fixed, decimals}; }
    static constexpr Precision significant(int digits) { return {Style::Significant, digits}; }
    static constexpr Precision scientific(int decimals) { return {Style::Scientific, decimals}; }
};

/// Throws std::runtime_error "QUANTITY is not a finite number (nan): no report is
/// written" unless `value` is finite; returns it.
double require_finite(double value, std::string_view quantity);

/// `value` with `decimals` decimals ("3707.3"). Throws for NaN or infinity, naming
/// `quantity`.
std::string format_number(double value, int decimals, std::string_view quantity);
std::string format_number(double value, Precision precision, std::string_view quantity);

/// The shortest text that reads back to the same double ("5900000", "0.1"): SI values
/// in CSV and JSON. Throws for NaN or infinity, naming `quantity`.
std::string format_exact(double value, std::string_view quantity);

/// For messages and labels: `digits` significant digits, as %g ("0.5", "2e+07");
/// NaN and infinity print as "nan" and "inf" (never throws).
std::string format_significant(double value, int digits = 6);

} // namespace rockshed::report
