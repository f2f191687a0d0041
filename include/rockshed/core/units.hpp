#pragma once
// SI inside; kN, ms, t and kN·s only at the report boundary. Every conversion the
// reports use is here, so that no other file multiplies by 1000.

namespace rockshed::units {

inline constexpr double standard_gravity = 9.80665; ///< [m/s²] (CGPM 1901, ISO 80000-3)

inline constexpr double N_per_kN = 1.0e3;
inline constexpr double ms_per_s = 1.0e3;
inline constexpr double kg_per_t = 1.0e3;

constexpr double to_kN(double newton) {
    return newton / N_per_kN;
}
constexpr double to_ms(double seconds) {
    return seconds * ms_per_s;
}
constexpr double to_t(double kilogram) {
    return kilogram / kg_per_t;
}
constexpr double to_kNs(double newton_seconds) {
    return newton_seconds / N_per_kN;
}
constexpr double to_kPa(double pascal) {
    return pascal / 1.0e3;
}
constexpr double to_MPa(double pascal) {
    return pascal / 1.0e6;
}
constexpr double from_kN(double kilonewton) {
    return kilonewton * N_per_kN;
}
constexpr double from_t(double tonne) {
    return tonne * kg_per_t;
}

inline constexpr double pi = 3.14159265358979323846;
constexpr double deg_to_rad(double deg) {
    return deg * pi / 180.0;
}
constexpr double rad_to_deg(double rad) {
    return rad * 180.0 / pi;
}

} // namespace rockshed::units
