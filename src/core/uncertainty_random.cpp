// The Monte Carlo's random numbers: SplitMix64, one stream per sample, and the normal
// quantile AS241 (include/rockshed/core/uncertainty.hpp).
#include "rockshed/core/error.hpp"
#include "rockshed/core/uncertainty.hpp"
#include "uncertainty_sampling.hpp"

#include <array>
#include <cmath>

namespace rockshed::core {

namespace {

using uncertainty_detail::num;

// Horner on ascending coefficients c[0] + c[1] x + … + c[7] x⁷.
double horner(const std::array<double, 8>& c, double x) {
    double acc = c[7];
    for (int k = 6; k >= 0; --k)
        acc = acc * x + c[static_cast<std::size_t>(k)];
    return acc;
}

// AS241 (PPND16) coefficients, Wichura 1988, ascending powers.
constexpr std::array<double, 8> as241_a{3.3871328727963666080e0,  1.3314166789178437745e+2,
                                        1.9715909503065514427e+3, 1.3731693765509461125e+4,
                                        4.5921953931549871457e+4, 6.7265770927008700853e+4,
                                        3.3430575583588128105e+4, 2.5090809287301226727e+3};
constexpr std::array<double, 8> as241_b{1.0,
                                        4.2313330701600911252e+1,
                                        6.8718700749205790830e+2,
                                        5.3941960214247511077e+3,
                                        2.1213794301586595867e+4,
                                        3.9307895800092710610e+4,
                                        2.8729085735721942674e+4,
                                        5.2264952788528545610e+3};
constexpr std::array<double, 8> as241_c{1.42343711074968357734e0,  4.63033784615654529590e0,
                                        5.76949722146069140550e0,  3.64784832476320460504e0,
                                        1.27045825245236838258e0,  2.41780725177450611770e-1,
                                        2.27238449892691845833e-2, 7.74545014278341407640e-4};
constexpr std::array<double, 8> as241_d{1.0,
                                        2.05319162663775882187e0,
                                        1.67638483018380384940e0,
                                        6.89767334985100004550e-1,
                                        1.48103976427480074590e-1,
                                        1.51986665636164571966e-2,
                                        5.47593808499534494600e-4,
                                        1.05075007164441684324e-9};
constexpr std::array<double, 8> as241_e{6.65790464350110377720e0,  5.46378491116411436990e0,
                                        1.78482653991729133580e0,  2.96560571828504891230e-1,
                                        2.65321895265761230930e-2, 1.24266094738807843860e-3,
                                        2.71155556874348757815e-5, 2.01033439929228813265e-7};
constexpr std::array<double, 8> as241_f{1.0,
                                        5.99832206555887937690e-1,
                                        1.36929880922735805310e-1,
                                        1.48753612908506148525e-2,
                                        7.86869131145613259100e-4,
                                        1.84631831751005468180e-5,
                                        1.42151175831644588870e-7,
                                        2.04426310338993978564e-15};

} // namespace

std::uint64_t splitmix64_mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

std::uint64_t splitmix64_next(std::uint64_t& state) {
    state += 0x9E3779B97F4A7C15ULL;
    return splitmix64_mix(state);
}

// The start of sample i's sequence: the seed and the index mixed separately, so that
// neighbouring indices (and neighbouring seeds) start far apart in the state space.
SampleStream::SampleStream(std::uint64_t seed, std::uint64_t sample_index)
    : state_(splitmix64_mix(seed ^ 0x6A09E667F3BCC909ULL) ^
             splitmix64_mix(sample_index + 0xBB67AE8584CAA73BULL)) {}

double SampleStream::uniform() {
    const std::uint64_t u = next_u64() >> 11; // 53 bits
    return (static_cast<double>(u) + 0.5) * 0x1.0p-53;
}

double SampleStream::standard_normal() {
    return normal_quantile(uniform());
}

double normal_quantile(double p) {
    if (!(p > 0.0 && p < 1.0))
        throw ParameterError("p", "the normal quantile needs p in (0, 1) (got " + num(p) + ")");
    const double q = p - 0.5;
    if (std::fabs(q) <= 0.425) {
        const double r = 0.180625 - q * q;
        return q * horner(as241_a, r) / horner(as241_b, r);
    }
    double r = std::sqrt(-std::log(q < 0.0 ? p : 1.0 - p));
    double z = 0.0;
    if (r <= 5.0) {
        r -= 1.6;
        z = horner(as241_c, r) / horner(as241_d, r);
    } else {
        r -= 5.0;
        z = horner(as241_e, r) / horner(as241_f, r);
    }
    return q < 0.0 ? -z : z;
}

} // namespace rockshed::core
