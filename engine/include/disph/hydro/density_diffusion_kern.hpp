// Density diffusion (/numerics/density_diffusion, docs/physics.md "Density diffusion"): the δ-term of δ-SPH
// (Antuono et al. 2010, Marrone et al. 2011; with shifting it is δ⁺-SPH, Sun et al. 2017), added to the
// continuity equation of ③ and ④:
//
//     D_i = δ h_i c_i Σ_j ψ_ij·∇_iW_ij(h_i) ΔV_j,    ψ_ij = 2 (ρ_j − ρ_i) x_ji/|x_ji|² − (⟨∇ρ⟩_i + ⟨∇ρ⟩_j)
//     ⟨∇ρ⟩_i = M_i⁻¹ Σ_j (ρ_j − ρ_i) ΔV_j ∇_iW_ij,    M_i = −Σ_j ΔV_j x_ij ⊗ ∇_iW_ij,   ΔV_j = m_j/ρ_j
//
// For a linear ρ each pair term is zero (the first part of ψ_ij is the difference along the pair, the second
// removes the linear part), so a hydrostatic column is left alone; what the term removes is the short-wave
// noise of ρ that the continuity equation accumulates, i.e. it damps sound at the particle scale. The sums run
// over fluid neighbours of the particle's own material: a density jump at an interface is physics, and a wall
// particle's density is a boundary value (walls.cpp), not a state.
#pragma once

#include "disph/core/box.hpp"
#include "disph/hydro/gradient_correction_kern.hpp"

#include <cmath>
#include <cstdint>
#include <span>

namespace disph::hydro {

// The fields the two sums read; every array covers fluid and wall particles (only fluid ones are read).
template <int Dim>
struct DiffusionView {
    const Vec<Dim>* x;
    const double* m;
    const double* rho;
    const double* h;
    const std::int32_t* material;
    std::size_t n_fluid;

    bool pairs(Index i, Index j) const {
        return static_cast<std::size_t>(j) < n_fluid && material[j] == material[i];
    }
};

// ⟨∇ρ⟩_i, the renormalised gradient over the pairs of DiffusionView::pairs.
template <int Dim, class Kernel>
Vec<Dim> renormalised_density_gradient(Index i, std::span<const Index> js, const DiffusionView<Dim>& f,
                                       const Box<Dim>& box) {
    const auto si = Kernel::scale(f.h[i]);
    const MinimumImage<Dim> image = box.minimum_image();
    Matrix<Dim> M{};
    Vec<Dim> g{};
    for (const Index j : js) {
        if (!f.pairs(i, j)) continue;
        const Vec<Dim> xij = image.separation(f.x[i], f.x[j]);
        const double q2 = norm2(xij) * si.inv_H * si.inv_H;
        if (q2 >= 1.0) continue;
        const Vec<Dim> grad = xij * Kernel::dWdr_over_r(std::sqrt(q2), si);
        const double dV = f.m[j] / f.rho[j];
        g += grad * ((f.rho[j] - f.rho[i]) * dV);
        for (int a = 0; a < Dim; ++a)
            for (int b = 0; b < Dim; ++b) M[a * Dim + b] -= dV * xij[a] * grad[b];
    }
    return matrix_times<Dim>(inverse_or_identity<Dim>(M).data(), g);
}

// Σ_j ψ_ij·∇_iW_ij ΔV_j, given ⟨∇ρ⟩ of every fluid particle; D_i is δ h_i c_i times this.
template <int Dim, class Kernel>
double density_diffusion_sum(Index i, std::span<const Index> js, const DiffusionView<Dim>& f,
                             const Vec<Dim>* grad_rho, const Box<Dim>& box) {
    const auto si = Kernel::scale(f.h[i]);
    const MinimumImage<Dim> image = box.minimum_image();
    double sum = 0.0;
    for (const Index j : js) {
        if (!f.pairs(i, j)) continue;
        const Vec<Dim> xij = image.separation(f.x[i], f.x[j]);
        const double r2 = norm2(xij);
        const double q2 = r2 * si.inv_H * si.inv_H;
        if (q2 >= 1.0 || r2 == 0.0) continue;
        const Vec<Dim> grad = xij * Kernel::dWdr_over_r(std::sqrt(q2), si);
        // ψ_ij·∇W with x_ji = −x_ij: 2 (ρ_j − ρ_i) (x_ji·∇W)/r² − (⟨∇ρ⟩_i + ⟨∇ρ⟩_j)·∇W
        const double psi_grad = -2.0 * (f.rho[j] - f.rho[i]) * dot(xij, grad) / r2 -
                                dot(grad_rho[i] + grad_rho[j], grad);
        sum += psi_grad * f.m[j] / f.rho[j];
    }
    return sum;
}

}  // namespace disph::hydro
