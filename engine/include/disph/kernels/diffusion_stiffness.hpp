// Stiffness of the explicit diffusion operators per kernel, for the viscous and conduction time steps.
//
// The normalised Brookshaw Laplacian of transport_kern.hpp, L u_i = Σ_j 2 ΔV_j |F_ij| (u_i − u_j) / N_i, has
// a spectral radius λ_max = σ_K / h² with σ_K set by the kernel shape: 2 h² ∫|F| dV in the continuum
// (k → ∞ of the symbol 2∫|F|(1 − cos k·x) dV, N = 1), on lattices within a few per cent of it
// (docs/diffusion-stiffness.csv from bench/diffusion_stiffness.cpp). The kick–drift–kick step with the stored rate is
// stable for λ_max Δt < 1 (docs/physics.md, "Time integration"), so Δt ≤ C h²/ν · σ_C2/σ_K gives every kernel
// the margin C σ_C2 = 0.875 at the default C = 0.125 that Wendland C2 has, and leaves C2's step unchanged.
#pragma once

#include "disph/kernels/kernel.hpp"

namespace disph::kernels {

// σ_K = h² λ_max: the continuum value 2 h² ∫|F| dV for the Wendland kernels (an upper bound of every lattice
// value measured for h_factor 1–2: square, triangular, cubic, hcp), the largest lattice value rounded up for the
// cubic spline, whose lattice radii exceed the continuum 40/7 (2-D) and 6 (3-D) by up to 1.7 % and 2.8 %.
constexpr double diffusion_stiffness(KernelType type, int dim) {
    const bool two = dim == 2;
    switch (type) {
        case KernelType::cubic_spline: return two ? 5.82 : 6.17;
        case KernelType::wendland_c2: return 7.0;
        case KernelType::wendland_c4: return two ? 9.0 : 55.0 / 6.0;
        case KernelType::wendland_c6: break;
    }
    return two ? 78.0 / 7.0 : 91.0 / 8.0;
}

// Factor of the viscous and conduction step factors: σ_C2/σ_K, exactly 1 for Wendland C2.
constexpr double diffusion_step_scale(KernelType type, int dim) {
    return diffusion_stiffness(KernelType::wendland_c2, dim) / diffusion_stiffness(type, dim);
}

}  // namespace disph::kernels
