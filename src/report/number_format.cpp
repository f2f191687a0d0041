#include "rockshed/report/number_format.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace rockshed::report {

double require_finite(double value, std::string_view quantity) {
    if (!std::isfinite(value))
        throw std::runtime_error(fmt::format("{} is not a finite number ({}): no report is written",
                                             quantity, format_significant(value)));
    return value;
}

std::string format_number(double value, int decimals, std::string_view quantity) {
    return format_number(value, Precision::fixed(decimals), quantity);
}

std::string format_number(double value, Precision precision, std::string_view quantity) {
    const double x = require_finite(value, quantity);
    switch (precision.style) {
    case Precision::Style::Fixed:
        return fmt::format("{:.{}f}", x, precision.digits);
    case Precision::Style::Significant:
        return fmt::format("{:.{}g}", x, precision.digits);
    case Precision::Style::Scientific:
        return fmt::format("{:.{}e}", x, precision.digits);
    }
    throw std::logic_error("format_number: unknown precision style");
}

std::string format_exact(double value, std::string_view quantity) {
    // fmt's default for a double is the shortest round-trip representation.
    return fmt::format("{}", require_finite(value, quantity));
}

std::string format_significant(double value, int digits) {
    return fmt::format("{:.{}g}", value, digits);
}

} // namespace rockshed::report
