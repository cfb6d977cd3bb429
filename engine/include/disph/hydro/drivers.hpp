// OpenMP drivers: each loops over fluid particles and calls one per-particle kernel.
#pragma once

#include "disph/core/box.hpp"
#include "disph/core/particles.hpp"
#include "disph/hydro/density_diffusion_kern.hpp"
#include "disph/hydro/density_kern.hpp"
#include "disph/hydro/force_kern.hpp"
#include "disph/hydro/gradient_correction_kern.hpp"
#include "disph/hydro/shifting_kern.hpp"
#include "disph/hydro/transport_kern.hpp"
#include "disph/neighbors/neighbor_list.hpp"
#include "disph/parallel/loops.hpp"

#include <cmath>
#include <vector>

namespace disph::hydro {

// Output of the smoothing pass for fluid particles: y_i, the divergence sum S_i and |curl sum|.
struct DensityPassOutput {
    std::vector<double>* y;
    std::vector<double>* div_sum;   // S_i, grad-h corrected
    std::vector<double>* curl_sum;
    std::vector<double>* gradh;     // G_i = (h_i/(D n̄_i)) ∂y_i/∂h_i / (1 + (h_i/(D n̄_i)) ∂n̄_i/∂h_i), 0 if !grad_h
};

template <int Dim, class Kernel, bool GradH>
void density_pass_with(const Particles<Dim>& p, const NeighborList<Dim>& nl, const Box<Dim>& box, Weight weight,
                       DensityPassOutput out) {
    const PairView<Dim> f = make_pair_view(p, weight, nullptr, nullptr);
    const auto n = static_cast<Index>(p.n_fluid);
    // Dynamic chunks: the sums do not depend on the schedule, and a thread that loses its core to
    // another process (a shared machine) no longer holds up the pass.
#pragma omp parallel for schedule(dynamic, parallel::heavy_chunk) if (parallel::split_heavy(n))
    for (Index i = 0; i < n; ++i) {
        const DensitySums<Dim> s = density_sums<Dim, Kernel, GradH>(i, nl.of(i), f, box);
        double G = 0.0;
        if constexpr (GradH) {
            const double c = p.h[i] / (Dim * s.n);
            const double omega = 1.0 + c * s.dn_dh;
            G = omega > 0.1 ? c * s.dy_dh / omega : 0.0;  // Ω ≤ 0.1 only at badly sampled edges
        }
        (*out.y)[i] = s.y;
        (*out.div_sum)[i] = GradH ? s.div - G * s.div1 : s.div;
        (*out.curl_sum)[i] = norm(s.curl);
        (*out.gradh)[i] = G;
    }
}

template <int Dim, class Kernel>
void density_pass(const Particles<Dim>& p, const NeighborList<Dim>& nl, const Box<Dim>& box, Weight weight,
                  bool grad_h, DensityPassOutput out) {
    if (grad_h) density_pass_with<Dim, Kernel, true>(p, nl, box, weight, out);
    else density_pass_with<Dim, Kernel, false>(p, nl, box, weight, out);
}

// Replaces the divergence sums S_i of the fluid particles by the gradient-corrected ones and writes C_i
// (Dim×Dim each) for the force pass (gradient_correction_kern.hpp).
template <int Dim, class Kernel>
void gradient_correction_pass(const Particles<Dim>& p, const NeighborList<Dim>& nl, const Box<Dim>& box,
                              Weight weight, std::vector<double>& div_sum, std::vector<double>& correction) {
    const PairView<Dim> f = make_pair_view(p, weight, nullptr, nullptr);
    const auto n = static_cast<Index>(p.n_fluid);
#pragma omp parallel for schedule(dynamic, parallel::heavy_chunk) if (parallel::split_heavy(n))
    for (Index i = 0; i < n; ++i) {
        const CorrectedDivergence<Dim> s = corrected_divergence<Dim, Kernel>(i, nl.of(i), f, box);
        div_sum[i] = s.div;
        for (int k = 0; k < Dim * Dim; ++k) correction[static_cast<std::size_t>(i) * Dim * Dim + k] = s.C[k];
    }
}

// correction: C_i of gradient_correction_pass with Corrected, unused otherwise.
template <int Dim, class Kernel, bool UseAV, bool Corrected = false>
void force_pass(Particles<Dim>& p, const NeighborList<Dim>& nl, const Box<Dim>& box, Weight weight,
                const std::vector<double>& p_over_y2, const std::vector<double>& gradh, const ArtificialViscosity& av,
                const Vec<Dim>& gravity, std::vector<double>& av_heating, const double* correction = nullptr) {
    PairView<Dim> f = make_pair_view(p, weight, p_over_y2.data(), gradh.data());
    f.correction = correction;
    const auto n = static_cast<Index>(p.n_fluid);
#pragma omp parallel for schedule(dynamic, parallel::heavy_chunk) if (parallel::split_heavy(n))
    for (Index i = 0; i < n; ++i) {
        const ForceSums<Dim> s = force_sums<Dim, Kernel, UseAV, Corrected>(i, nl.of(i), f, box, av);
        p.a[i] = s.accel + gravity;
        p.vsig[i] = s.vsig;
        av_heating[i] = s.heating;
    }
}

template <int Dim, class Kernel>
void laplacian_moment_pass(const Particles<Dim>& p, const NeighborList<Dim>& nl, const Box<Dim>& box,
                           std::vector<double>& moment) {
    const auto n = static_cast<Index>(p.n_fluid);
#pragma omp parallel for schedule(dynamic, parallel::heavy_chunk) if (parallel::split_heavy(n))
    for (Index i = 0; i < n; ++i)
        moment[i] = laplacian_moment<Dim, Kernel>(i, nl.of(i), p.x.data(), p.m.data(), p.rho.data(), p.h.data(), box);
}

// Adds the viscous acceleration to p.a (after force_pass) and writes m_i c_V,i dT_i/dt of the
// transport terms to heat [W].
template <int Dim, class Kernel, ViscousOperator Viscous, bool Conduct>
void transport_pass(Particles<Dim>& p, const NeighborList<Dim>& nl, const Box<Dim>& box, const TransportView<Dim>& f,
                    std::vector<double>& heat) {
    const auto n = static_cast<Index>(p.n_fluid);
#pragma omp parallel for schedule(dynamic, parallel::heavy_chunk) if (parallel::split_heavy(n))
    for (Index i = 0; i < n; ++i) {
        const TransportSums<Dim> s = transport_sums<Dim, Kernel, Viscous, Conduct>(i, nl.of(i), f, box);
        if constexpr (Viscous != ViscousOperator::none) p.a[i] += s.accel;
        heat[i] = s.heat;
    }
}

// Particle shifting (shifting_kern.hpp): the displacement δr_i of every fluid particle for a step and the first-order
// changes δr_i·∇f of its density, temperature and velocity, all from the current state (applied by the caller).
template <int Dim>
struct ShiftOutput {
    std::vector<Vec<Dim>>* displacement;
    std::vector<double>* drho;
    std::vector<double>* dT;
    std::vector<Vec<Dim>>* dv;
};

template <int Dim, class Kernel>
void shifting_pass(const Particles<Dim>& p, const NeighborList<Dim>& nl, const Box<Dim>& box, double h_factor,
                   double scale_per_h, ShiftOutput<Dim> out) {
    const ShiftView<Dim> f{p.x.data(), p.v.data(), p.m.data(), p.rho.data(), p.T.data(), p.h.data(), h_factor};
    const auto n = static_cast<Index>(p.n_fluid);
#pragma omp parallel for schedule(dynamic, parallel::heavy_chunk) if (parallel::split_heavy(n))
    for (Index i = 0; i < n; ++i) {
        const ShiftSums<Dim> s = shift_sums<Dim, Kernel>(i, nl.of(i), f, box);
        const Vec<Dim> d = shift_displacement<Dim>(s, scale_per_h * p.h[i], p.h[i] / h_factor);
        const Matrix<Dim> C = inverse_or_identity<Dim>(s.M);
        const Vec<Dim> grad_rho = matrix_times<Dim>(C.data(), s.grad_rho);
        const Vec<Dim> grad_T = matrix_times<Dim>(C.data(), s.grad_T);
        Vec<Dim> dv{};
        for (int a = 0; a < Dim; ++a) {
            Vec<Dim> row;  // ∇v_a, corrected: (C applied to the gradient of component a)
            for (int b = 0; b < Dim; ++b) row[b] = s.grad_v[a * Dim + b];
            dv[a] = dot(d, matrix_times<Dim>(C.data(), row));
        }
        (*out.displacement)[i] = d;
        (*out.drho)[i] = dot(d, grad_rho);
        (*out.dT)[i] = dot(d, grad_T);
        (*out.dv)[i] = dv;
    }
}

// Density diffusion (density_diffusion_kern.hpp): adds D_i = δ h_i c_i Σ_j ψ_ij·∇_iW_ij ΔV_j to the density rate of
// every fluid particle; grad_rho (one entry per fluid particle) receives ⟨∇ρ⟩, which the second loop reads.
template <int Dim, class Kernel>
void density_diffusion_pass(const Particles<Dim>& p, const NeighborList<Dim>& nl, const Box<Dim>& box, double delta,
                            std::vector<Vec<Dim>>& grad_rho, std::vector<double>& drhodt) {
    const DiffusionView<Dim> f{p.x.data(), p.m.data(), p.rho.data(), p.h.data(), p.material.data(), p.n_fluid};
    const auto n = static_cast<Index>(p.n_fluid);
#pragma omp parallel for schedule(dynamic, parallel::heavy_chunk) if (parallel::split_heavy(n))
    for (Index i = 0; i < n; ++i) grad_rho[i] = renormalised_density_gradient<Dim, Kernel>(i, nl.of(i), f, box);
#pragma omp parallel for schedule(dynamic, parallel::heavy_chunk) if (parallel::split_heavy(n))
    for (Index i = 0; i < n; ++i)
        drhodt[i] += delta * p.h[i] * p.cs[i] * density_diffusion_sum<Dim, Kernel>(i, nl.of(i), f, grad_rho.data(), box);
}

}  // namespace disph::hydro
