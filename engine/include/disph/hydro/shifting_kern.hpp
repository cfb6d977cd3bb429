// Particle shifting (/numerics/shifting, docs/physics.md "Particle shifting"): the δ⁺-SPH displacement of
// Sun et al. (2017), after Lind et al. (2012), which moves particles down the gradient of their kernel sum
// towards an even arrangement, with the fields re-evaluated at the new position to first order:
//
//     δr_i = −C_δ (2h_i)² (U Δt / h_i) Σ_j [1 + R (W_ij/W(Δx_i))^n] ΔV_j ∇_iW_ij(h_i),   R = 0.2, n = 4
//     f_i ← f_i + δr_i·(∇f)_i,   (∇f)_i = C_i Σ_j (f_j − f_i) ΔV_j ∇_iW_ij(h_i)            (f = ρ, T, v)
//
// with U the largest fluid speed, ΔV_j = m_j/ρ_j (wall particles included: they complete the support) and
// C_i = M_i⁻¹ the gradient correction (gradient_correction_kern.hpp), which makes (∇f)_i exact for linear f.
// At a free surface the support is cut and the displacement points out of the fluid: by the smallest
// eigenvalue λ_i of M_i (1 inside, ≈ 0.5 at a flat surface), particles with λ_i < 0.4 are not shifted and
// those with λ_i ≤ 0.75 only along the surface, n_i = −Σ_j ΔV_j ∇_iW_ij normalised (Sun et al. 2017).
#pragma once

#include "disph/core/box.hpp"
#include "disph/hydro/gradient_correction_kern.hpp"

#include <algorithm>
#include <cmath>
#include <span>

namespace disph::hydro {

// The fields a shift sum reads; every array covers fluid and wall particles.
template <int Dim>
struct ShiftView {
    const Vec<Dim>* x;
    const Vec<Dim>* v;
    const double* m;
    const double* rho;
    const double* T;
    const double* h;
    double h_factor;  // Δx_i = h_i / h_factor, the spacing of W(Δx_i) in the anti-clumping term
};

template <int Dim>
struct ShiftSums {
    Vec<Dim> shift{};      // Σ_j [1 + R (W_ij/W(Δx_i))^n] ΔV_j ∇_iW_ij
    Vec<Dim> support{};    // Σ_j ΔV_j ∇_iW_ij: the gradient of the kernel sum, into the fluid at a surface
    Matrix<Dim> M{};       // −Σ_j ΔV_j x_ij ⊗ ∇_iW_ij
    Vec<Dim> grad_rho{};   // Σ_j (ρ_j − ρ_i) ΔV_j ∇_iW_ij, uncorrected
    Vec<Dim> grad_T{};
    Matrix<Dim> grad_v{};  // (∇v)_ab = Σ_j (v_j − v_i)_a ΔV_j (∇_iW_ij)_b
};

inline constexpr double shifting_R = 0.2;
inline constexpr int shifting_n = 4;
inline constexpr double shifting_surface_lambda = 0.4;  // below: a free-surface particle, not shifted
inline constexpr double shifting_bulk_lambda = 0.75;    // above: the full displacement
inline constexpr double shifting_max_fraction = 0.1;    // |δr_i| ≤ this × Δx_i per step

template <int Dim, class Kernel>
ShiftSums<Dim> shift_sums(Index i, std::span<const Index> js, const ShiftView<Dim>& f, const Box<Dim>& box) {
    const auto si = Kernel::scale(f.h[i]);
    const double w_dx = Kernel::W(1.0 / (2.0 * f.h_factor), si);  // W at one spacing, q = Δx/(2h)
    const MinimumImage<Dim> image = box.minimum_image();
    ShiftSums<Dim> s;
    for (const Index j : js) {
        const Vec<Dim> xij = image.separation(f.x[i], f.x[j]);
        const double q2 = norm2(xij) * si.inv_H * si.inv_H;
        if (q2 >= 1.0) continue;
        const double q = std::sqrt(q2);
        const double dV = f.m[j] / f.rho[j];
        const Vec<Dim> grad = xij * Kernel::dWdr_over_r(q, si);
        const double ratio = Kernel::W(q, si) / w_dx;
        const double r2 = ratio * ratio;
        s.shift += grad * (dV * (1.0 + shifting_R * r2 * r2));
        s.support += grad * dV;
        s.grad_rho += grad * ((f.rho[j] - f.rho[i]) * dV);
        s.grad_T += grad * ((f.T[j] - f.T[i]) * dV);
        const Vec<Dim> vji = f.v[j] - f.v[i];
        for (int a = 0; a < Dim; ++a)
            for (int b = 0; b < Dim; ++b) {
                s.M[a * Dim + b] -= dV * xij[a] * grad[b];
                s.grad_v[a * Dim + b] += vji[a] * dV * grad[b];
            }
    }
    return s;
}

// The smallest eigenvalue of the symmetric part of M (M is symmetric up to round-off).
template <int Dim>
double smallest_eigenvalue(const Matrix<Dim>& M) {
    if constexpr (Dim == 2) {
        const double a = M[0], d = M[3], b = 0.5 * (M[1] + M[2]);
        return 0.5 * (a + d) - std::sqrt(0.25 * (a - d) * (a - d) + b * b);
    } else {
        // Trigonometric solution of the characteristic cubic of a symmetric 3×3 matrix.
        const double a00 = M[0], a11 = M[4], a22 = M[8];
        const double a01 = 0.5 * (M[1] + M[3]), a02 = 0.5 * (M[2] + M[6]), a12 = 0.5 * (M[5] + M[7]);
        const double off = a01 * a01 + a02 * a02 + a12 * a12;
        const double q = (a00 + a11 + a22) / 3.0;
        const double p2 = (a00 - q) * (a00 - q) + (a11 - q) * (a11 - q) + (a22 - q) * (a22 - q) + 2.0 * off;
        if (p2 <= 0.0) return q;
        const double p = std::sqrt(p2 / 6.0);
        const double b00 = (a00 - q) / p, b11 = (a11 - q) / p, b22 = (a22 - q) / p;
        const double b01 = a01 / p, b02 = a02 / p, b12 = a12 / p;
        const double det = b00 * (b11 * b22 - b12 * b12) - b01 * (b01 * b22 - b12 * b02) + b02 * (b01 * b12 - b11 * b02);
        const double phi = std::acos(std::clamp(0.5 * det, -1.0, 1.0)) / 3.0;
        return q + 2.0 * p * std::cos(phi + 2.0 * M_PI / 3.0);
    }
}

// The displacement of particle i for a step: scale = C_δ (2h_i)² U Δt / h_i; the free-surface treatment and
// the bound |δr_i| ≤ shifting_max_fraction Δx_i of the header.
template <int Dim>
Vec<Dim> shift_displacement(const ShiftSums<Dim>& s, double scale, double dx) {
    const double lambda = smallest_eigenvalue<Dim>(s.M);
    if (!(lambda >= shifting_surface_lambda)) return {};
    Vec<Dim> d = s.shift * (-scale);
    if (lambda <= shifting_bulk_lambda) {
        const double n2 = norm2(s.support);
        if (n2 > 0.0) d -= s.support * (dot(d, s.support) / n2);  // keep the part along the surface
    }
    const double len = norm(d), max_len = shifting_max_fraction * dx;
    if (len > max_len) d *= max_len / len;
    return d;
}

}  // namespace disph::hydro
