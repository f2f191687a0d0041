#pragma once
// The pressure on the slab over time and distance, p(r, t), of a finite-cushion run: the
// data a slab's finite-element model takes as its load (`rockshed impact --slab-pressure
// FILE`; docs/model.md, "The finite cushion", "The pressure on the slab over time").
//
// At each time the force over the static load F_t(t) is spread as the finite cushion
// spreads its peak (src/core/finite_cushion.cpp): the footprint of the block at its
// current penetration S(t) (a strip of half-width A'/2 in 2D, a disc of radius √(A'/π) in
// 3D), smeared with sd (T − S(t)) tan β, and core::slab_pressure (transmitted_force.hpp:
// 2D the smeared strip, 3D the Gaussian of the same second moment). Where the block
// reaches the slab the history ends at its entry into the compacted layer h_c, and one more
// time carries the bounding force F_b spread over h_c tan β (the `reaches_slab` regime's
// number, not a history: the row says so).
#include "rockshed/core/finite_cushion.hpp"

#include <cstddef>
#include <vector>

namespace rockshed::core {

struct SlabPressureHistory {
    std::vector<double> times;    ///< t [s] from the first contact, non-decreasing (the bound's row
                                  ///< may share the last time)
    std::vector<double> radii;    ///< r [m] from the impact point (2D: x), ascending from 0
    std::vector<double> force;    ///< F_t(t) over the static load [N | N/m], one per time
    std::vector<bool> bound;      ///< true for the reaches_slab bound's time, one per time
    std::vector<double> pressure; ///< p [Pa], times × radii, row i = times[i]
    double at(std::size_t time, std::size_t radius) const {
        return pressure[time * radii.size() + radius];
    }
};

/// The radii of the history: `count` >= 2 points from 0 to the footprint at full engagement
/// plus 3 sd of the spread at depth T (99.7 % of the Gaussian beyond the footprint) [m].
std::vector<double> slab_pressure_radii(const ImpactModel& model,
                                        const FiniteCushionConstants& constants,
                                        std::size_t count = 41);

/// p(r, t) of a run kept with its waveform (FiniteCushionSettings::keep_waveform), on
/// `interval` [s] > 0 from the first contact to the waveform's end (linear between the
/// run's samples). Throws ParameterError without a waveform, a bad interval or radii.
SlabPressureHistory slab_pressure_history(const ImpactModel& model,
                                          const FiniteCushionConstants& constants,
                                          const FiniteCushionResult& result,
                                          const std::vector<double>& radii, double interval);

} // namespace rockshed::core
