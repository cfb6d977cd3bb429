// Spectral radius of the discrete normalised Brookshaw Laplacian on a perfect lattice (Fourier symbol).
//
// The operator of transport_kern.hpp for a uniform coefficient, (L u)_i = Σ_j w_ij (u_i − u_j) with
// w_ij = 2 ΔV |F_ij| / N and N = (1/D) Σ_j ΔV |F_ij| |x_ij|² (laplacian_moment), has on a lattice with a
// basis of B equivalent sites the symbol M_ab(k) = δ_ab Σ_j w_j − Σ_{j ∈ b} w_j e^{ik·(x_j − x_a)}; the
// spectral radius is max over k (Brillouin zone) of the largest eigenvalue of M. All lengths are in units
// of h, so the result is h² λ_max. The smoothing length is h_factor times the mean spacing V^{1/D}, V the
// volume per point, and dx the nearest-neighbour distance, as in the scene builder (lattice.hpp).
#pragma once

#include "disph/kernels/kernel.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

namespace disph::stiffness {

enum class LatticeKind { cubic, hexagonal };  // square / cubic; triangular / hcp

inline std::string to_string(LatticeKind l) { return l == LatticeKind::cubic ? "cubic" : "hexagonal"; }

template <int Dim>
using Point = std::array<double, Dim>;

template <int Dim>
struct LatticeCell {
    std::array<Point<Dim>, Dim> a{};   // primitive vectors, nearest-neighbour distance 1
    std::vector<Point<Dim>> basis;      // sites in the cell (1 or 2)
    double volume_per_site = 1.0;
};

template <int Dim>
LatticeCell<Dim> make_cell(LatticeKind kind) {
    LatticeCell<Dim> c;
    if (kind == LatticeKind::cubic) {
        for (int d = 0; d < Dim; ++d) c.a[d][d] = 1.0;
        c.basis.push_back(Point<Dim>{});
        return c;
    }
    const double s3 = std::sqrt(3.0);
    if constexpr (Dim == 2) {
        c.a = {Point<2>{1.0, 0.0}, Point<2>{0.5, 0.5 * s3}};
        c.basis.push_back(Point<2>{});
        c.volume_per_site = 0.5 * s3;
    } else {
        const double cz = 2.0 * std::sqrt(2.0 / 3.0);  // ABAB layers sqrt(2/3) apart
        c.a = {Point<3>{1.0, 0.0, 0.0}, Point<3>{0.5, 0.5 * s3, 0.0}, Point<3>{0.0, 0.0, cz}};
        c.basis.push_back(Point<3>{});
        c.basis.push_back(Point<3>{0.5, s3 / 6.0, 0.5 * cz});
        c.volume_per_site = 0.5 * s3 * cz / 2.0;  // dx³/√2
    }
    return c;
}

template <int Dim>
struct Neighbour {
    Point<Dim> x;    // x_j − x_a
    int site = 0;    // basis index b of j
    double w = 0.0;  // 2 ΔV |F| / N
};

// Neighbours within the support of every basis site a (the sites are equivalent, so N is common).
template <int Dim, class Kernel>
std::vector<std::vector<Neighbour<Dim>>> neighbours(const LatticeCell<Dim>& c, double h_factor) {
    const double spacing = std::pow(c.volume_per_site, 1.0 / Dim);
    const double scale = 1.0 / (h_factor * spacing);  // lengths in units of h
    const double dV = std::pow(scale, Dim) * c.volume_per_site;
    const double H = Kernel::support_factor;
    const int nmax = static_cast<int>(std::ceil(H / scale)) + 2;
    std::vector<std::vector<Neighbour<Dim>>> out(c.basis.size());
    for (std::size_t a = 0; a < c.basis.size(); ++a) {
        double moment = 0.0;
        std::array<int, 3> n{};
        const int n2 = Dim == 3 ? nmax : 0;
        for (n[0] = -nmax; n[0] <= nmax; ++n[0])
            for (n[1] = -nmax; n[1] <= nmax; ++n[1])
                for (n[2] = -n2; n[2] <= n2; ++n[2])
                    for (std::size_t b = 0; b < c.basis.size(); ++b) {
                        Point<Dim> x{};
                        double r2 = 0.0;
                        for (int d = 0; d < Dim; ++d) {
                            x[d] = c.basis[b][d] - c.basis[a][d];
                            for (int e = 0; e < Dim; ++e) x[d] += n[e] * c.a[e][d];
                            x[d] *= scale;
                            r2 += x[d] * x[d];
                        }
                        if (r2 == 0.0 || r2 >= H * H) continue;
                        const double F = -Kernel::dWdr_over_r(std::sqrt(r2), 1.0);
                        moment += dV * F * r2 / Dim;
                        out[a].push_back(Neighbour<Dim>{x, static_cast<int>(b), 2.0 * dV * F});
                    }
        for (auto& nb : out[a]) nb.w /= moment;
    }
    return out;
}

// Largest eigenvalue of M(k) for one k (B = 1 or 2: the 2 × 2 Hermitian case in closed form).
template <int Dim>
double symbol_max(const std::vector<std::vector<Neighbour<Dim>>>& nbs, const Point<Dim>& k) {
    const std::size_t B = nbs.size();
    std::complex<double> M[2][2] = {};
    for (std::size_t a = 0; a < B; ++a)
        for (const auto& nb : nbs[a]) {
            double phase = 0.0;
            for (int d = 0; d < Dim; ++d) phase += k[d] * nb.x[d];
            M[a][a] += nb.w;
            M[a][nb.site] -= nb.w * std::polar(1.0, phase);
        }
    if (B == 1) return M[0][0].real();
    const double p = 0.5 * (M[0][0].real() + M[1][1].real()), q = 0.5 * (M[0][0].real() - M[1][1].real());
    return p + std::sqrt(q * q + std::norm(M[0][1]));
}

// max_k over a grid of `grid`^D points of the reciprocal cell, then refined by a shrinking pattern search
// around the best grid point; the result is h² λ_max.
template <int Dim, class Kernel>
double spectral_radius(LatticeKind kind, double h_factor, int grid) {
    const LatticeCell<Dim> c = make_cell<Dim>(kind);
    const auto nbs = neighbours<Dim, Kernel>(c, h_factor);
    const double scale = 1.0 / (h_factor * std::pow(c.volume_per_site, 1.0 / Dim));
    // Reciprocal vectors of the scaled cell: B_i · a_j = 2π δ_ij (a_j scaled to units of h).
    std::array<Point<Dim>, Dim> rec{};
    if constexpr (Dim == 2) {
        const auto& a0 = c.a[0];
        const auto& a1 = c.a[1];
        const double det = (a0[0] * a1[1] - a0[1] * a1[0]) * scale;
        rec[0] = {2 * std::numbers::pi * a1[1] / det, -2 * std::numbers::pi * a1[0] / det};
        rec[1] = {-2 * std::numbers::pi * a0[1] / det, 2 * std::numbers::pi * a0[0] / det};
    } else {
        auto cross = [](const Point<3>& u, const Point<3>& v) {
            return Point<3>{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
        };
        const Point<3> c12 = cross(c.a[1], c.a[2]);
        const double vol = (c.a[0][0] * c12[0] + c.a[0][1] * c12[1] + c.a[0][2] * c12[2]) * scale;
        for (int i = 0; i < 3; ++i) {
            const Point<3> ci = cross(c.a[(i + 1) % 3], c.a[(i + 2) % 3]);
            for (int d = 0; d < 3; ++d) rec[i][d] = 2 * std::numbers::pi * ci[d] / vol;
        }
    }
    auto k_of = [&](const Point<Dim>& t) {  // t in cell fractions
        Point<Dim> k{};
        for (int i = 0; i < Dim; ++i)
            for (int d = 0; d < Dim; ++d) k[d] += t[i] * rec[i][d];
        return k;
    };
    Point<Dim> best_t{};
    double best = 0.0;
    std::array<int, 3> g{};
    const int g2 = Dim == 3 ? grid : 1;
    for (g[0] = 0; g[0] < grid; ++g[0])
        for (g[1] = 0; g[1] < grid; ++g[1])
            for (g[2] = 0; g[2] < g2; ++g[2]) {
                Point<Dim> t{};
                for (int i = 0; i < Dim; ++i) t[i] = static_cast<double>(g[i]) / grid;
                const double v = symbol_max<Dim>(nbs, k_of(t));
                if (v > best) best = v, best_t = t;
            }
    for (double step = 0.5 / grid; step > 1e-6; step *= 0.5) {
        bool moved = true;
        while (moved) {
            moved = false;
            for (int i = 0; i < Dim; ++i)
                for (const double sgn : {-1.0, 1.0}) {
                    Point<Dim> t = best_t;
                    t[i] += sgn * step;
                    const double v = symbol_max<Dim>(nbs, k_of(t));
                    if (v > best) best = v, best_t = t, moved = true;
                }
        }
    }
    return best;
}

// The continuum value h² max_k 2∫|F|(1 − cos k·x) dV / 1 → 2 h² ∫|F| dV (k → ∞; the moment N is 1), by
// composite Simpson in r on 4000 panels (the cubic spline's joint q = 1/2 is a node).
template <int Dim, class Kernel>
double continuum_stiffness() {
    const int panels = 4000;
    const double H = Kernel::support_factor, dr = H / panels;
    auto g = [&](double r) { return -Kernel::dWdr_over_r(r, 1.0) * (Dim == 2 ? r : r * r); };
    double s = g(0.0) + g(H);
    for (int m = 1; m < panels; ++m) s += (m % 2 ? 4.0 : 2.0) * g(m * dr);
    return 2.0 * (Dim == 2 ? 2.0 : 4.0) * std::numbers::pi * s * dr / 3.0;
}

}  // namespace disph::stiffness
