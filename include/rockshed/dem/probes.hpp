#pragma once
// Probes of a DEM state (seed paper Sect. 2.3, Fig. 4): the stress of a particle from
// its contact forces, and the stress of a cell as the area-weighted sum over the
// particles in it. Pure functions of a World; they never change it.
#include "rockshed/dem/world.hpp"

#include <vector>

namespace rockshed::dem {

/// Stress of every body (particle = rigid clump or block), compression positive:
///   σ_ij^(p) = −(1/V^(p)) Σ_c x_i^(c) F_j^(c)
/// (seed paper Sect. 2.3, eq. for σ^(p); Love–Weber; O'Sullivan 2011 Sect. 10.3), with
/// x^(c) the contact point relative to the particle's centre of mass and F^(c) the
/// contact force on the particle. V^(p) = Σ π r² × 1 m over its discs. Two opposite
/// inward forces f at ±a give σ = +2 a f / V > 0: compression is positive, as in soil
/// mechanics. The tensor is not symmetric out of equilibrium; σxy and σyx are kept.
struct ParticleStresses {
    std::vector<double> sxx, syy, sxy, syx; ///< [Pa] per body
    std::vector<double> area;               ///< V^(p) [m²] (per metre of depth)
};

ParticleStresses particle_stresses(const World& world);

/// Mean principal stress in 2D: σm = (σ1 + σ2)/2 = (σxx + σyy)/2 [Pa] (the trace is
/// invariant, so no eigenvalues are needed).
inline double mean_principal_stress(double sxx, double syy) {
    return 0.5 * (sxx + syy);
}

/// Stress of one rectangular cell: σ_ij^(r) = (1/V^(r)) Σ_p σ_ij^(p) V^(p ∩ r) (seed paper
/// Sect. 2.3, eq. for σ^(r)), V^(r) the cell area, V^(p ∩ r) the exact area of the
/// particle's discs inside the cell (a particle straddling two cells is shared by area).
/// Only free bodies (sand) count: the block and the boundary are not cushion.
struct CellStress {
    double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0; ///< [m]
    double sxx = 0.0, syy = 0.0, sxy = 0.0;        ///< [Pa]
    double solid_area = 0.0;                       ///< sand area in the cell [m²]
    double mean_stress() const { return mean_principal_stress(sxx, syy); }
};

/// `exclude_body`: a free body left out (the block), or −1 for none.
CellStress cell_stress(const World& world, const ParticleStresses& stresses, double x0, double x1,
                       double y0, double y1, long long exclude_body = -1);

} // namespace rockshed::dem
