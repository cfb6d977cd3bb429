// Kernel-gradient correction for the continuity scheme ③ (/numerics/gradient_correction): ∇̃_iW_ij = C_i ∇_iW_ij with C_i = M_i⁻¹,
//     M_i = −Σ_j ΔV_j x_ij ⊗ ∇_iW_ij(h_i),   ΔV_j = m_j/ρ_j          (Bonet & Lok 1999; M = I in the continuum)
// so that Σ_j ΔV_j (f_j − f_i) ∇̃_iW_ij = ∇f exactly for a linear f on any particle arrangement. The DISPH
// divergence of a volume-preserving linear flow (a shear) is then zero: the arrangement's kernel sum no longer
// enters the density, and the elastic-like shear stiffness G ≈ P S''(γ)/S it gives a plain SPH lattice under a
// pressure P (docs/rti.md, "The restoring force") is gone. The force uses the same corrected gradients
// (force_kern.hpp), so the thermal energy still changes by exactly the pressure work.
#pragma once

#include "disph/core/box.hpp"
#include "disph/hydro/pair_view.hpp"

#include <array>
#include <cmath>
#include <span>

namespace disph::hydro {

template <int Dim>
using Matrix = std::array<double, Dim * Dim>;  // row-major

template <int Dim>
constexpr Matrix<Dim> identity_matrix() {
    Matrix<Dim> a{};
    for (int k = 0; k < Dim; ++k) a[k * Dim + k] = 1.0;
    return a;
}

// a x for a row-major Dim×Dim matrix a.
template <int Dim>
Vec<Dim> matrix_times(const double* a, const Vec<Dim>& x) {
    Vec<Dim> y{};
    for (int r = 0; r < Dim; ++r)
        for (int c = 0; c < Dim; ++c) y[r] += a[r * Dim + c] * x[c];
    return y;
}

// M⁻¹, or the identity where det M < min_det: a particle with almost no neighbours on one side (det M is
// ≈ 1 in the bulk, ≈ 0.5 at a free surface in 2-D) keeps the plain gradient instead of an unbounded one.
inline constexpr double correction_min_det = 0.1;

template <int Dim>
Matrix<Dim> inverse_or_identity(const Matrix<Dim>& m) {
    if constexpr (Dim == 2) {
        const double det = m[0] * m[3] - m[1] * m[2];
        if (!(det > correction_min_det)) return identity_matrix<2>();
        return {m[3] / det, -m[1] / det, -m[2] / det, m[0] / det};
    } else {
        const double c00 = m[4] * m[8] - m[5] * m[7], c01 = m[5] * m[6] - m[3] * m[8], c02 = m[3] * m[7] - m[4] * m[6];
        const double det = m[0] * c00 + m[1] * c01 + m[2] * c02;
        if (!(det > correction_min_det)) return identity_matrix<3>();
        const double s = 1.0 / det;
        return {c00 * s, (m[2] * m[7] - m[1] * m[8]) * s, (m[1] * m[5] - m[2] * m[4]) * s,
                c01 * s, (m[0] * m[8] - m[2] * m[6]) * s, (m[2] * m[3] - m[0] * m[5]) * s,
                c02 * s, (m[1] * m[6] - m[0] * m[7]) * s, (m[0] * m[4] - m[1] * m[3]) * s};
    }
}

template <int Dim>
struct CorrectedDivergence {
    Matrix<Dim> C{};    // M_i⁻¹
    double div = 0.0;   // Σ_j x_j v_ij·C_i∇_iW_ij(h_i), the divergence sum S_i of density_kern.hpp, corrected
};

// One pass for both: M_i and T_ab = Σ_j x_j (v_ij)_a (∇_iW_ij)_b, then S_i = Σ_ab C_ab T_ab.
template <int Dim, class Kernel>
CorrectedDivergence<Dim> corrected_divergence(Index i, std::span<const Index> js, const PairView<Dim>& f,
                                              const Box<Dim>& box) {
    const auto si = Kernel::scale(f.h[i]);
    const MinimumImage<Dim> image = box.minimum_image();
    Matrix<Dim> M{}, T{};
    for (const Index j : js) {
        const Vec<Dim> xij = image.separation(f.x[i], f.x[j]);
        const double q2 = norm2(xij) * si.inv_H * si.inv_H;
        if (q2 >= 1.0) continue;
        const double g = Kernel::dWdr_over_r(std::sqrt(q2), si);  // ∇_iW_ij(h_i) = x_ij g
        const double dV = f.m[j] / f.rho[j];
        const Vec<Dim> vij = f.v[i] - f.v[j];
        for (int a = 0; a < Dim; ++a)
            for (int b = 0; b < Dim; ++b) {
                M[a * Dim + b] -= dV * xij[a] * xij[b] * g;
                T[a * Dim + b] += f.weight[j] * vij[a] * xij[b] * g;
            }
    }
    CorrectedDivergence<Dim> out;
    out.C = inverse_or_identity<Dim>(M);
    for (int k = 0; k < Dim * Dim; ++k) out.div += out.C[k] * T[k];
    return out;
}

}  // namespace disph::hydro
