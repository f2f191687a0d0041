#pragma once
// The allowed interval of a number, in one place: the packing's field table
// (dem/packing_fields.hpp) and the case schema's keys (input/case_schema.hpp) hold one,
// validate() and the case readers check against it, and every message of a value
// outside it describes it the same way.
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <string_view>

namespace rockshed::core {

/// [lo, hi] with open or closed ends (an infinite end: no bound on that side).
struct Range {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool lo_inclusive = true;
    bool hi_inclusive = true;

    bool contains(double x) const {
        return (lo_inclusive ? x >= lo : x > lo) && (hi_inclusive ? x <= hi : x < hi);
    }
    /// "in [1, 3] m", "in (0, 10)", ">= 0", "> 0 kg", "<= 90 deg", "a finite number".
    std::string describe(std::string_view unit) const {
        const std::string u = unit.empty() ? "" : " " + std::string(unit);
        const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
        if (has_lo && has_hi)
            return "in " + std::string(lo_inclusive ? "[" : "(") + number(lo) + ", " + number(hi) +
                   (hi_inclusive ? "]" : ")") + u;
        if (has_lo)
            return (lo_inclusive ? ">= " : "> ") + number(lo) + u;
        if (has_hi)
            return (hi_inclusive ? "<= " : "< ") + number(hi) + u;
        return "a finite number" + u;
    }

    static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), false, true}; }
    static Range non_negative() {
        return {0.0, std::numeric_limits<double>::infinity(), true, true};
    }
    static Range closed(double lo, double hi) { return {lo, hi, true, true}; }
    static Range open(double lo, double hi) { return {lo, hi, false, false}; }
    static Range any() { return {}; }

  private:
    static std::string number(double x) { // %g: 6 significant digits
        char buf[32];
        std::snprintf(buf, sizeof buf, "%g", x);
        return buf;
    }
};

} // namespace rockshed::core
