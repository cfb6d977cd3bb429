// The propagator: the passes of one SSPH/DISPH evaluation and the kick–drift–kick step.
#include "disph/sim/simulation.hpp"

#include "disph/hydro/drivers.hpp"
#include "disph/hydro/smoothing_length_kern.hpp"
#include "disph/kernels/diffusion_stiffness.hpp"
#include "disph/kernels/kernel.hpp"
#include "disph/parallel/loops.hpp"
#include "disph/sim/closed_volume.hpp"
#include "disph/sim/parallel_error.hpp"
#include "disph/sim/verlet_skin.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace disph {

DiffusionLimits diffusion_factors(const Scenario& sc, int dim) {
    // The full stress diffuses compression with η + (ζ + (1 − 2/D)η) = 3η, three times the shear rate: its
    // step is a third (the discrete spectral radius is 2.5–2.8 times the Laplacian's at h = 1.3–2 Δx).
    const double viscous_stiffness = sc.physics.viscous_stress == PhysicsSpec::ViscousStress::full ? 3.0 : 1.0;
    // The kernel's Laplacian stiffness relative to Wendland C2's (1 for C2), kernels/diffusion_stiffness.hpp.
    const double kernel_scale = kernels::diffusion_step_scale(sc.numerics.kernel, dim);
    return DiffusionLimits{nullptr, nullptr, sc.numerics.viscous_factor / viscous_stiffness * kernel_scale,
                           sc.numerics.conduction_factor * kernel_scale, sc.numerics.inertia_factor};
}

namespace {

std::string particle_state(std::size_t i, double rho, double T, double P) {
    std::ostringstream os;
    os << "particle " << i << " (rho = " << rho << " kg/m^3, T = " << T << " K, P = " << P << " Pa)";
    return os.str();
}

SimulationError eos_range(const eos::RangeError& e, std::size_t i, double rho, double T, double P) {
    return SimulationError("eos-range", std::string(e.what()) + " at " + particle_state(i, rho, T, P));
}

// The sums and extremes of diagnostics(), combined as block_sum does.
struct FluidTotals {
    double ke = 0, pe = 0, psum = 0, mx = 0, my = 0, mz = 0, vmax = 0, mach = 0;
    double pmin = std::numeric_limits<double>::infinity(), pmax = -std::numeric_limits<double>::infinity();

    FluidTotals& operator+=(const FluidTotals& o) {
        ke += o.ke;
        pe += o.pe;
        psum += o.psum;
        mx += o.mx;
        my += o.my;
        mz += o.mz;
        vmax = std::max(vmax, o.vmax);
        mach = std::max(mach, o.mach);
        pmin = std::min(pmin, o.pmin);
        pmax = std::max(pmax, o.pmax);
        return *this;
    }
};

}  // namespace

template <int Dim>
Box<Dim> make_box(const Scenario& sc) {
    Box<Dim> box;
    for (int k = 0; k < Dim; ++k) {
        box.lo[k] = sc.domain_min[k];
        box.hi[k] = sc.domain_max[k];
        box.periodic[k] = sc.boundaries[k].lower.type == SideSpec::Type::periodic;
    }
    return box;
}

template <int Dim>
Simulation<Dim>::Simulation(const Scenario& sc, Particles<Dim> particles, bool restart)
    : sc_(sc), materials_(make_material_table(sc)), box_(make_box<Dim>(sc)), p_(std::move(particles)) {
    for (int k = 0; k < Dim; ++k) gravity_[k] = sc.physics.gravity[k];
    disph_ = sc.numerics.scheme != Scheme::ssph;
    const std::size_t n_state = p_.size();
    // Wall geometry always comes from the scenario; on a restart the wall state comes from the snapshot.
    Particles<Dim> fluid_only = p_;
    fluid_only.resize(p_.n_fluid);
    walls_ = build_walls(sc_, box_, fluid_only);
    faces_ = wall_faces(sc_, box_, walls_.spacing);
    if (restart) {
        if (fluid_only.size() != n_state)
            throw SimulationError("restart-mismatch", "the snapshot holds " + std::to_string(n_state - p_.n_fluid) +
                                                          " wall particles, the scenario makes " +
                                                          std::to_string(walls_.size()));
    } else {
        p_ = std::move(fluid_only);
    }
    const std::size_t n = p_.size();
    for (auto* v : {&y_, &p_over_y2_, &av_heating_, &gradh_}) v->assign(n, 0.0);
    if (sc_.numerics.scheme == Scheme::disph_iterative) p_iter_.assign(n, 0.0);
    v_half_.resize(p_.n_fluid);
    for (auto* v : {&T_old_, &rho_old_, &dTdt_old_, &drhodt_old_}) v->resize(p_.n_fluid);
    if (sc_.numerics.gradient_correction) correction_.assign(p_.n_fluid * Dim * Dim, 0.0);
    if (sc_.numerics.shifting) displacement_.resize(p_.n_fluid);
    if (sc_.numerics.density_diffusion > 0.0) density_gradient_.resize(p_.n_fluid);
    if (transports()) {
        transport_heat_.assign(p_.n_fluid, 0.0);
        laplacian_moment_.assign(p_.n_fluid, 1.0);
        eta_.resize(p_.n_fluid);
        kappa_.resize(p_.n_fluid);
        for (std::size_t i = 0; i < p_.n_fluid; ++i) {
            const Material& mat = materials_[static_cast<std::size_t>(p_.material[i])];
            eta_[i] = mat.viscosity;
            kappa_[i] = mat.conductivity;
        }
    }
    check_walls();
    const double closed = closed_domain_volume(sc_, box_, fluid_volume());
    if (shifts_density()) closed_volume_ = closed;
    const bool relative = relative_pressure_force(closed > 0.0);
    if (restart) {
        thermal_integrated_ = thermal_energy();  // unless the snapshot's ledger is resumed (runner.cpp)
        if (relative) pressure_reference_ = lowest_fluid_pressure();  // unless the snapshot's is resumed
        return;
    }
    for (std::size_t i = 0; i < p_.n_fluid; ++i) {
        p_.balsara[i] = 1.0;
        eos_at(i);
        p_.Y[i] = p_.P[i] * p_.m[i] / p_.rho[i];
        p_.pbar[i] = disph_ ? p_.P[i] : p_.rho[i];
    }
    if (relative) pressure_reference_ = lowest_fluid_pressure();
    update_neighbors();
    update_walls_from(p_.P);
    evaluate();
    thermal_rate_known_ = true;
    thermal_integrated_ = thermal_energy();
}

template <int Dim>
Simulation<Dim>::Simulation(const Scenario& sc, Particles<Dim> fluid) : Simulation(sc, std::move(fluid), false) {}

template <int Dim>
Simulation<Dim>::Simulation(const Scenario& sc, Particles<Dim> state, double time, std::uint64_t step)
    : Simulation(sc, std::move(state), true) {
    time_ = time;
    step_ = step;
}

template <int Dim>
double Simulation<Dim>::c_V_of(std::size_t i) const {
    return p_.c_V[i];
}

template <int Dim>
void Simulation<Dim>::eos_at(std::size_t i) {
    const Material& mat = materials_[static_cast<std::size_t>(p_.material[i])];
    eos::State st;
    try {
        st = mat.eos->eval(p_.rho[i], p_.T[i]);
    } catch (const eos::RangeError& e) {
        throw eos_range(e, i, p_.rho[i], p_.T[i], p_.P[i]);
    }
    p_.P[i] = disph_ ? std::max(st.P, sc_.numerics.pressure_floor) : st.P;
    p_.cs[i] = std::sqrt(std::max(st.cs2, 0.0));
    p_.gamma_th[i] = st.gamma_th;
    p_.c_V[i] = mat.c_V.value_or(st.c_V);
}

template <int Dim>
void Simulation<Dim>::check_pressure_positive() const {
    if (!disph_) return;
    const auto n = static_cast<Index>(p_.n_fluid);
    Index bad = n;
#pragma omp parallel for reduction(min : bad) schedule(dynamic, parallel::light_chunk) if (parallel::split_light(n))
    for (Index i = 0; i < n; ++i)
        if (!(p_.P[i] > 0.0)) bad = std::min(bad, i);
    if (bad < n)
        throw SimulationError("non-positive-pressure",
                              "DISPH needs p > 0 but " + particle_state(static_cast<std::size_t>(bad), p_.rho[bad],
                                                                       p_.T[bad], p_.P[bad]) +
                                  " has none; set /numerics/pressure_floor or start at a higher pressure");
}

// DISPH wall particles carry y_w = p̄_w: the marker's smoothed pressure for ③ (update_wall_smoothed_pressure),
// p̄_w = P_w for ① and ④; their force factor is P_w/p̄_w² (0 for an empty marker).
template <int Dim>
void Simulation<Dim>::wall_pressure_factors() {
    for (std::size_t i = p_.n_fluid; i < p_.size(); ++i)
        p_over_y2_[i] = p_.pbar[i] > 0.0 ? p_.P[i] / (p_.pbar[i] * p_.pbar[i]) : 0.0;
}

template <int Dim>
void Simulation<Dim>::update_neighbors() {
    // The lists hold every pair within (1+skin)·2·max(h_i, h_j) of the build. A pair is still covered
    // while each particle keeps h_i + d_max <= (1+skin) h_i(build), d_max the largest displacement since.
    // The skin of the next build follows from how fast this one was used up (sim/verlet_skin.hpp).
    const auto n = static_cast<Index>(p_.n_fluid);
    bool rebuild = x_at_build_.size() != p_.n_fluid;
    const std::vector<double>& h_build = adaptive_h() ? h_at_build_ : p_.h;  // a fixed h stays what it was
    double used = 0.0;  // max_i (h_i + d_max) / h_i(build) - 1
    if (!rebuild) {
        double moved2 = 0.0;
        int outgrown = 0;
#pragma omp parallel if (parallel::split_light(n))
        {
#pragma omp for reduction(max : moved2) schedule(dynamic, parallel::light_chunk)
        for (Index i = 0; i < n; ++i) moved2 = std::max(moved2, norm2(box_.separation(p_.x[i], x_at_build_[i])));
#pragma omp single
        max_displacement_ = std::sqrt(moved2);
#pragma omp for reduction(max : outgrown, used) schedule(dynamic, parallel::light_chunk)
        for (Index i = 0; i < n; ++i) {
            if (p_.h[i] + max_displacement_ > (1.0 + skin_) * h_build[i]) outgrown = 1;
            used = std::max(used, (p_.h[i] + max_displacement_) / h_build[i] - 1.0);
        }
        }
        rebuild = outgrown != 0;
    }
    if (!rebuild) return;
    // With adaptive h the skin also bounds each Newton step of h (update_smoothing_lengths): a smaller one
    // would clamp them more often and change the converged h, so it stays at its largest there.
    const double max_skin = sc_.numerics.neighbor_skin;
    if (adaptive_h()) skin_ = max_skin;
    else if (x_at_build_.size() != p_.n_fluid) skin_ = VerletSkin::first(max_skin);
    else skin_ = VerletSkin::next(used, steps_since_build_, max_skin);
    const double scale = kernels::CubicSpline<Dim>::support_factor * (1.0 + skin_);
    neighbors_.build(box_, p_.x, p_.h, p_.n_fluid, scale);
    build_marker_neighbors(walls_, box_, p_, scale);
    x_at_build_.assign(p_.x.begin(), p_.x.begin() + n);
    if (adaptive_h()) h_at_build_.assign(p_.h.begin(), p_.h.begin() + n);
    max_displacement_ = 0.0;
    steps_since_build_ = 0;
}

template <int Dim>
void Simulation<Dim>::update_smoothing_lengths() {
    const double target = std::pow(2.0 * sc_.numerics.h_factor, Dim);
    const auto n = static_cast<Index>(p_.n_fluid);
    constexpr int max_newton = 8;
    constexpr double max_change = 1.2;  // per Newton step
    for (int iter = 0; iter < max_newton; ++iter) {
        update_neighbors();
        double change = 0.0;
        int clamped = 0;
        kernels::with_kernel<Dim>(sc_.numerics.kernel, [&](auto K) {
            using Kernel = decltype(K);
#pragma omp parallel for reduction(max : change, clamped) schedule(dynamic, parallel::heavy_chunk) if (parallel::split_heavy(n))
            for (Index i = 0; i < n; ++i) {
                const hydro::NumberDensity nd =
                    hydro::number_density<Dim, Kernel>(p_.x[i], p_.h[i], neighbors_.of(i), p_.x.data(), box_);
                double h = hydro::newton_smoothing_length<Dim>(p_.h[i], nd, target, max_change);
                const double h_list = (1.0 + skin_) * h_at_build_[i] - max_displacement_;  // what the list covers
                if (h > h_list) {
                    h = h_list;
                    clamped = 1;
                }
                change = std::max(change, std::abs(h - p_.h[i]) / p_.h[i]);
                p_.h[i] = h;
            }
        });
        if (change < 1e-6 && !clamped) break;
    }
}

// The divergence and curl sums go to p_.divv and p_.curlv, which the scheme then turns into ∇·v and |∇×v| in place.
template <int Dim>
void Simulation<Dim>::smooth(hydro::Weight weight) {
    kernels::with_kernel<Dim>(sc_.numerics.kernel, [&](auto K) {
        hydro::density_pass<Dim, decltype(K)>(p_, neighbors_, box_, weight, adaptive_h(),
                                              {&y_, &p_.divv, &p_.curlv, &gradh_});
    });
}

template <int Dim>
void Simulation<Dim>::update_walls_from(const std::vector<double>& pressure) {
    if (walls_.empty()) return;
    update_walls(walls_, box_, p_, pressure.data(), gravity_, wall_options(), sc_.numerics.kernel);
}

template <int Dim>
WallUpdate Simulation<Dim>::wall_options() const {
    return WallUpdate{sc_.numerics.wall_correction, sc_.numerics.pressure_floor, sc_.physics.viscosity || conducts()};
}

template <int Dim>
void Simulation<Dim>::ssph_density() {
    smooth(hydro::Weight::mass);
    const auto n = static_cast<Index>(p_.n_fluid);
    ParallelError err;
#pragma omp parallel for schedule(dynamic, parallel::heavy_chunk) if (parallel::split_heavy(n))
    for (Index i = 0; i < n; ++i) {
        err.run([&] {
            p_.rho[i] = y_[i];
            p_.pbar[i] = y_[i];
            eos_at(i);
            p_.Y[i] = p_.P[i] * p_.m[i] / p_.rho[i];
            p_.divv[i] = -p_.divv[i] / y_[i];
        });
    }
    err.rethrow();
    update_walls_from(p_.P);
    const auto n_all = static_cast<Index>(p_.size());
#pragma omp parallel for schedule(dynamic, parallel::light_chunk) if (parallel::split_light(n_all))
    for (Index i = 0; i < n_all; ++i) p_over_y2_[i] = p_.rho[i] > 0.0 ? p_.P[i] / (p_.rho[i] * p_.rho[i]) : 0.0;
}

template <int Dim>
void Simulation<Dim>::disph_continuity_Y() {
    const auto n = static_cast<Index>(p_.n_fluid);
    ParallelError err;
#pragma omp parallel for schedule(dynamic, parallel::heavy_chunk) if (parallel::split_heavy(n))
    for (Index i = 0; i < n; ++i) {
        err.run([&] {
            eos_at(i);                                   // §4 step 2: non-smoothed P = p(ρ, T)
            p_.Y[i] = p_.P[i] * p_.m[i] / p_.rho[i];     // §4 step 3: Y = P ΔV
        });
    }
    err.rethrow();
    check_pressure_positive();
    update_walls_from(p_.P);
    smooth(hydro::Weight::Y);                                   // §4 step 4: p̄ = Σ Y W
    if (sc_.numerics.gradient_correction) {
        kernels::with_kernel<Dim>(sc_.numerics.kernel, [&](auto K) {
            hydro::gradient_correction_pass<Dim, decltype(K)>(p_, neighbors_, box_, hydro::Weight::Y, p_.divv,
                                                              correction_);
        });
    }
    const bool smoothed = sc_.numerics.scheme == Scheme::disph_smoothed;
#pragma omp parallel for schedule(dynamic, parallel::light_chunk) if (parallel::split_light(n))
    for (Index i = 0; i < n; ++i) {
        p_.pbar[i] = y_[i];
        // §4 step 1, Dρ/Dt = -ρ ∇·v with the divergence that matches the force, so that the thermal energy
        // change equals the pressure work: (P_i/p̄_i²) Σ Y_j v_ij·∇W for ③, which also stays bounded at a
        // pressure jump, and (1/P_i) Σ Y_j v_ij·∇W for ④ (= (m/Y) Σ …, docs/method.md §4), where 1/P_i becomes
        // 1/(p̄_i/2) if P_i < p̄_i/2 (a free surface: P_i at the floor, its neighbours' far above) so that
        // Y_j/P_i ≫ ΔV_j cannot blow the density up (docs/physics.md).
        p_.divv[i] = smoothed ? -p_.P[i] / (y_[i] * y_[i]) * p_.divv[i]
                              : -p_.divv[i] / std::max(p_.P[i], 0.5 * y_[i]);
        p_.drhodt[i] = -p_.rho[i] * p_.divv[i];
        const double y = smoothed ? y_[i] : p_.P[i];    // ③ smoothed or ④ raw pressure in the force
        p_over_y2_[i] = p_.P[i] / (y * y);
    }
    if (sc_.numerics.density_diffusion > 0.0) {
        // δ h c with the sound speed of the equations solved: with the variable inertia factor ξ it is c/√ξ (the
        // CFL step is √ξ times longer), so the term keeps its strength per step, δ C_CFL, at any ξ.
        const double delta = sc_.numerics.density_diffusion / std::sqrt(sc_.numerics.inertia_factor);
        kernels::with_kernel<Dim>(sc_.numerics.kernel, [&](auto K) {
            hydro::density_diffusion_pass<Dim, decltype(K)>(p_, neighbors_, box_, delta, density_gradient_, p_.drhodt);
        });
    }
    if (smoothed && !walls_.empty()) update_wall_smoothed_pressure(walls_, box_, p_, wall_options(), sc_.numerics.kernel);
    wall_pressure_factors();
}

template <int Dim>
void Simulation<Dim>::disph_iterative_Y() {
    const auto n = static_cast<Index>(p_.n_fluid);
    const double tol = sc_.numerics.iteration_tolerance;
    std::copy(p_.P.begin(), p_.P.begin() + n, p_iter_.begin());
    double residual = std::numeric_limits<double>::infinity();
    iterations_ = 0;
    ParallelError err;
    while (residual > tol) {
        if (iterations_ == sc_.numerics.iteration_max) {
            std::ostringstream os;
            os << "DISPH iteration for Y did not converge: relative change " << residual << " > tolerance " << tol
               << " after " << iterations_ << " iterations at step " << step_;
            throw SimulationError("iteration-not-converged", os.str());
        }
        ++iterations_;
#pragma omp parallel for schedule(dynamic, parallel::heavy_chunk) if (parallel::split_heavy(n))
        for (Index i = 0; i < n; ++i) {
            err.run([&] {
                const Material& mat = materials_[static_cast<std::size_t>(p_.material[i])];
                if (!(p_iter_[i] > 0.0))
                    throw SimulationError("non-positive-pressure", "DISPH iteration reached p <= 0 at " +
                                                                       particle_state(i, p_.rho[i], p_.T[i], p_iter_[i]));
                p_.rho[i] = mat.eos->rho_from_PT(p_iter_[i], p_.T[i], p_.rho[i]);
                p_.Y[i] = p_iter_[i] * p_.m[i] / p_.rho[i];
            });
        }
        err.rethrow();
        update_walls_from(p_iter_);
        smooth(hydro::Weight::Y);
        residual = 0.0;
#pragma omp parallel for reduction(max : residual) schedule(dynamic, parallel::light_chunk) if (parallel::split_light(n))
        for (Index i = 0; i < n; ++i) {
            residual = std::max(residual, std::abs(y_[i] - p_iter_[i]) / p_iter_[i]);
            p_iter_[i] = std::max(y_[i], sc_.numerics.pressure_floor);
        }
    }
#pragma omp parallel for schedule(dynamic, parallel::heavy_chunk) if (parallel::split_heavy(n))
    for (Index i = 0; i < n; ++i) {
        err.run([&] {
            const Material& mat = materials_[static_cast<std::size_t>(p_.material[i])];
            p_.rho[i] = mat.eos->rho_from_PT(p_iter_[i], p_.T[i], p_.rho[i]);
            eos_at(i);
            p_.Y[i] = p_.P[i] * p_.m[i] / p_.rho[i];
            p_.pbar[i] = y_[i];
            p_.divv[i] = -p_.divv[i] / y_[i];
            p_over_y2_[i] = 1.0 / y_[i];  // converged: P = p̄
        });
    }
    err.rethrow();
    wall_pressure_factors();
}

template <int Dim>
void Simulation<Dim>::shear_switch() {
    const auto n = static_cast<Index>(p_.n_fluid);
    const bool use = sc_.physics.artificial_viscosity && sc_.physics.balsara;
#pragma omp parallel for schedule(dynamic, parallel::light_chunk) if (parallel::split_light(n))
    for (Index i = 0; i < n; ++i) {
        p_.curlv[i] /= y_[i];
        const double div = std::abs(p_.divv[i]);
        p_.balsara[i] = use ? div / (div + p_.curlv[i] + 1e-4 * p_.cs[i] / p_.h[i]) : 1.0;
    }
}

template <int Dim>
bool Simulation<Dim>::relative_pressure_force(bool closed) const {
    switch (sc_.numerics.pressure_force) {
        case NumericsSpec::PressureForce::absolute: return false;
        case NumericsSpec::PressureForce::automatic:  // ③ and SSPH: ④ kept the absolute force (docs/physics.md)
            return closed && sc_.numerics.shifting &&
                   (sc_.numerics.scheme == Scheme::disph_smoothed || sc_.numerics.scheme == Scheme::ssph);
        case NumericsSpec::PressureForce::relative:
            if (!closed)
                throw SpecError("/numerics/pressure_force",
                                "\"relative\" needs a fluid that fills a domain closed on every side by walls or periodic "
                                "axes: a free surface or an empty space needs the absolute pressure");
            return true;
    }
    return false;
}

template <int Dim>
double Simulation<Dim>::lowest_fluid_pressure() const {
    const auto P = std::span(p_.P).first(p_.n_fluid);
    return P.empty() ? 0.0 : *std::min_element(P.begin(), P.end());
}

// The force's pressure factors P_i/y_i² become (P_i − p_ref)/y_i² (docs/physics.md, "The pressure force in a closed
// container"); the pair stays antisymmetric, and the continuity and temperature equations keep the full P.
template <int Dim>
void Simulation<Dim>::relative_pressure_factors() {
    const auto n = static_cast<Index>(p_.size());
#pragma omp parallel for schedule(static) if (parallel::split_light(n))
    for (Index i = 0; i < n; ++i)
        if (p_.P[i] > 0.0) p_over_y2_[i] *= 1.0 - pressure_reference_ / p_.P[i];
}

template <int Dim>
void Simulation<Dim>::forces() {
    const hydro::ArtificialViscosity av{sc_.physics.av_alpha, sc_.physics.av_beta};
    if (pressure_reference_ > 0.0) relative_pressure_factors();
    const hydro::Weight weight = disph_ ? hydro::Weight::Y : hydro::Weight::mass;
    kernels::with_kernel<Dim>(sc_.numerics.kernel, [&](auto K) {
        using Kernel = decltype(K);
        const bool corrected = sc_.numerics.gradient_correction;
        const double* C = correction_.data();
        if (sc_.physics.artificial_viscosity && corrected)
            hydro::force_pass<Dim, Kernel, true, true>(p_, neighbors_, box_, weight, p_over_y2_, gradh_, av, gravity_, av_heating_, C);
        else if (sc_.physics.artificial_viscosity)
            hydro::force_pass<Dim, Kernel, true>(p_, neighbors_, box_, weight, p_over_y2_, gradh_, av, gravity_, av_heating_);
        else if (corrected)
            hydro::force_pass<Dim, Kernel, false, true>(p_, neighbors_, box_, weight, p_over_y2_, gradh_, av, gravity_, av_heating_, C);
        else
            hydro::force_pass<Dim, Kernel, false>(p_, neighbors_, box_, weight, p_over_y2_, gradh_, av, gravity_, av_heating_);
    });
}

template <int Dim>
bool Simulation<Dim>::conducts() const {
    return sc_.physics.conduction && !sc_.physics.isothermal;
}

template <int Dim>
bool Simulation<Dim>::transports() const {
    return sc_.physics.viscosity || conducts();
}

template <int Dim>
void Simulation<Dim>::transport() {
    if (!transports()) return;
    const bool viscous = sc_.physics.viscosity;
    const hydro::TransportView<Dim> f{p_.x.data(),   p_.v.data(),   p_.m.data(),
                                      p_.rho.data(), p_.h.data(),   p_.T.data(),
                                      eta_.data(),   kappa_.data(), walls_.isothermal.data(),
                                      laplacian_moment_.data(), p_.n_fluid};
    kernels::with_kernel<Dim>(sc_.numerics.kernel, [&](auto K) {
        using Kernel = decltype(K);
        if (sc_.numerics.laplacian_normalisation)
            hydro::laplacian_moment_pass<Dim, Kernel>(p_, neighbors_, box_, laplacian_moment_);
        const auto pass = [&]<hydro::ViscousOperator Viscous>() {
            if (conducts()) hydro::transport_pass<Dim, Kernel, Viscous, true>(p_, neighbors_, box_, f, transport_heat_);
            else hydro::transport_pass<Dim, Kernel, Viscous, false>(p_, neighbors_, box_, f, transport_heat_);
        };
        using Op = hydro::ViscousOperator;
        if (!viscous) pass.template operator()<Op::none>();
        else if (sc_.physics.viscous_stress == PhysicsSpec::ViscousStress::full) pass.template operator()<Op::full_stress>();
        else pass.template operator()<Op::laplacian>();
    });
}

// Variable inertia method: ξ ρ Dv/Dt = −∇p + ∇·τ + ρ g (docs/physics.md), every acceleration over ξ.
template <int Dim>
void Simulation<Dim>::scale_inertia() {
    const double xi = sc_.numerics.inertia_factor;
    if (xi == 1.0) return;
    const auto n = static_cast<Index>(p_.n_fluid);
#pragma omp parallel for schedule(dynamic, parallel::light_chunk) if (parallel::split_light(n))
    for (Index i = 0; i < n; ++i) p_.a[i] *= 1.0 / xi;
}

template <int Dim>
void Simulation<Dim>::temperature_rate() {
    const auto n = static_cast<Index>(p_.n_fluid);
    const bool isothermal = sc_.physics.isothermal;
    const bool transports = this->transports();
#pragma omp parallel for schedule(dynamic, parallel::light_chunk) if (parallel::split_light(n))
    for (Index i = 0; i < n; ++i) {
        // DT/Dt = -γ_th T ∇·v + (Φ_AV + (conduction + viscous heating) / m) / c_V   (docs/method.md §2)
        p_.dTdt[i] = isothermal ? 0.0
                                : -p_.gamma_th[i] * p_.T[i] * p_.divv[i] +
                                      (av_heating_[i] + (transports ? transport_heat_[i] / p_.m[i] : 0.0)) / c_V_of(i);
    }
}

template <int Dim>
void Simulation<Dim>::evaluate() {
    if (adaptive_h()) update_smoothing_lengths();
    update_neighbors();
    switch (sc_.numerics.scheme) {
        case Scheme::ssph: ssph_density(); break;
        case Scheme::disph_iterative: disph_iterative_Y(); break;
        case Scheme::disph_smoothed:
        case Scheme::disph_raw: disph_continuity_Y(); break;
    }
    shear_switch();
    forces();
    transport();
    scale_inertia();
    temperature_rate();
    thermal_rate_ = thermal_rate();
}

// The energy equation the temperature equation is built from (docs/method.md §2): Du/Dt = −(P/ρ)∇·v + Φ + Q/m,
// with the scheme's own ∇·v, which is what makes Σ m Du/Dt equal minus the work of the pair forces.
template <int Dim>
double Simulation<Dim>::thermal_rate() const {
    const auto n = static_cast<Index>(p_.n_fluid);
    const bool heats = !sc_.physics.isothermal;
    const bool transports = this->transports();
    return parallel::block_sum<double>(n, parallel::split_light(n), [&](Index i, double& rate) {
        rate -= p_.P[i] * p_.m[i] / p_.rho[i] * p_.divv[i];
        if (heats) rate += p_.m[i] * av_heating_[i] + (transports ? transport_heat_[i] : 0.0);
    });
}

template <int Dim>
double Simulation<Dim>::thermal_energy() const {
    const auto n = static_cast<Index>(p_.n_fluid);
    return parallel::block_sum<double>(n, parallel::split_heavy(n), [&](Index i, double& th) {
        th += p_.m[i] * materials_[static_cast<std::size_t>(p_.material[i])].eos->internal_energy(p_.rho[i], p_.T[i]);
    });
}

template <int Dim>
void Simulation<Dim>::fill_internal_energy() {
    const auto n = static_cast<Index>(p_.n_fluid);
#pragma omp parallel for schedule(dynamic, parallel::light_chunk) if (parallel::split_heavy(n))
    for (Index i = 0; i < n; ++i)
        p_.u[i] = materials_[static_cast<std::size_t>(p_.material[i])].eos->internal_energy(p_.rho[i], p_.T[i]);
}

template <int Dim>
TimeStep Simulation<Dim>::next_timestep(double t_next, Limiter clip_reason) const {
    DiffusionLimits diff = diffusion_factors(sc_, Dim);
    diff.eta = sc_.physics.viscosity ? eta_.data() : nullptr;
    diff.k = conducts() ? kappa_.data() : nullptr;
    TimeStep ts = stable_timestep(p_, sc_.numerics.cfl, sc_.numerics.force_factor, diff);
    if (!(ts.dt > 0.0) || !std::isfinite(ts.dt))
        throw SimulationError("bad-timestep", "no finite positive time step (dt = " + std::to_string(ts.dt) + ")");
    if (time_ + ts.dt >= t_next) ts = TimeStep{t_next - time_, clip_reason};
    return ts;
}

template <int Dim>
double Simulation<Dim>::max_speed() const {
    const auto n = static_cast<Index>(p_.n_fluid);
    double v2 = 0.0;
#pragma omp parallel for reduction(max : v2) schedule(dynamic, parallel::light_chunk) if (parallel::split_light(n))
    for (Index i = 0; i < n; ++i) v2 = std::max(v2, norm2(p_.v[i]));
    return std::sqrt(v2);
}

// δr_i = −C_δ (2h_i)² (U Δt/h_i) Σ_j [1 + R (W_ij/W(Δx))^n] ΔV_j ∇_iW_ij from the state of the last evaluation
// (hydro/shifting_kern.hpp). Its neighbour lists cover it, except on the first step after a restart, which has none.
// δr_i·∇ρ, δr_i·∇T and δr_i·∇v go to rho_old_, T_old_ and v_half_, which the drift of advance() applies, then
// overwrites with the old state: no array of their own.
template <int Dim>
void Simulation<Dim>::shift(double dt) {
    if (x_at_build_.size() != p_.n_fluid) update_neighbors();
    const double scale_per_h = sc_.numerics.shifting_factor * 4.0 * max_speed() * dt;
    kernels::with_kernel<Dim>(sc_.numerics.kernel, [&](auto K) {
        hydro::shifting_pass<Dim, decltype(K)>(p_, neighbors_, box_, sc_.numerics.h_factor, scale_per_h,
                                               {&displacement_, &rho_old_, &T_old_, &v_half_});
    });
    if (shifts_density()) conserve_shifted_volume();
}

// ρ is a state variable of the continuity schemes only; the others compute it from the positions.
template <int Dim>
bool Simulation<Dim>::continuity_density() const {
    return has_continuity_equation(sc_.numerics.scheme);
}

template <int Dim>
bool Simulation<Dim>::shifts_density() const {
    return sc_.numerics.shifting && continuity_density();
}

// Summed in order: the state must not depend on the thread count.
template <int Dim>
double Simulation<Dim>::fluid_volume() const {
    double volume = 0.0;
    for (std::size_t i = 0; i < p_.n_fluid; ++i) volume += p_.m[i] / p_.rho[i];
    return volume;
}

// A fluid is not stretched below the pressure floor: where this step's evaluation found a particle at the floor
// and its new (ρ, T) still gives less, ρ is raised to the floor's density at T, and the fluid opens between the
// particles instead (cavitation; docs/physics.md, "Free surface and p ≤ 0").
template <int Dim>
void Simulation<Dim>::hold_floor_density() {
    const double floor = sc_.numerics.pressure_floor;
    const auto n = static_cast<Index>(p_.n_fluid);
    ParallelError err;
#pragma omp parallel for schedule(dynamic, parallel::light_chunk) if (parallel::split_light(n))
    for (Index i = 0; i < n; ++i) {
        if (p_.P[i] > floor) continue;
        err.run([&] {
            const eos::Eos& eos = *materials_[static_cast<std::size_t>(p_.material[i])].eos;
            try {
                if (eos.pressure(p_.rho[i], p_.T[i]) < floor) p_.rho[i] = eos.rho_from_PT(floor, p_.T[i], p_.rho[i]);
            } catch (const eos::RangeError& e) {
                throw eos_range(e, static_cast<std::size_t>(i), p_.rho[i], p_.T[i], p_.P[i]);
            }
        });
    }
    err.rethrow();
}

template <int Dim>
void Simulation<Dim>::keep_closed_volume() {
    const double scale = fluid_volume() / closed_volume_;
    const auto n = static_cast<Index>(p_.n_fluid);
#pragma omp parallel for schedule(dynamic, parallel::light_chunk) if (parallel::split_light(n))
    for (Index i = 0; i < n; ++i) p_.rho[i] *= scale;
}

// Shifting re-samples the fluid, it does not compress it: the first-order changes ρ_i + δr_i·∇ρ are scaled by one
// factor so that the total volume Σ m_i/ρ_i is what it was (docs/physics.md, "Particle shifting").
template <int Dim>
void Simulation<Dim>::conserve_shifted_volume() {
    const auto n = static_cast<Index>(p_.n_fluid);
    std::vector<double>& drho = rho_old_;  // δr_i·∇ρ until the drift (shift())
    double before = 0.0, after = 0.0;  // summed in order: the state must not depend on the thread count
    for (Index i = 0; i < n; ++i) {
        before += p_.m[i] / p_.rho[i];
        after += p_.m[i] / (p_.rho[i] + drho[i]);
    }
    const double scale = after / before;
#pragma omp parallel for schedule(dynamic, parallel::light_chunk) if (parallel::split_light(n))
    for (Index i = 0; i < n; ++i) drho[i] = (p_.rho[i] + drho[i]) * scale - p_.rho[i];
}

template <int Dim>
void Simulation<Dim>::check_walls() const {
    if (!faces_.any()) return;
    if (const auto where = find_wall_penetration(faces_, p_))
        throw SimulationError("wall-penetration", *where + " at step " + std::to_string(step_));
}

template <int Dim>
void Simulation<Dim>::advance(const TimeStep& ts) {
    const double dt = ts.dt;
    const auto n = static_cast<Index>(p_.n_fluid);
    const bool shifting = sc_.numerics.shifting;
    if (shifting) shift(dt);
    const bool shift_rho = shifts_density();
    const bool shift_T = shifting && !sc_.physics.isothermal;
    const bool guard = faces_.any();
    std::uint64_t limited = 0;
#pragma omp parallel for reduction(+ : limited) schedule(dynamic, parallel::light_chunk) if (parallel::split_light(n))
    for (Index i = 0; i < n; ++i) {
        Vec<Dim> v_half = p_.v[i] + p_.a[i] * (0.5 * dt);
        Vec<Dim> d = v_half * dt;
        if (shifting) {  // the changes shift() left in v_half_, rho_old_ and T_old_, overwritten below
            d += displacement_[i];
            v_half += v_half_[i];
            if (shift_rho) p_.rho[i] += rho_old_[i];
            if (shift_T) p_.T[i] += T_old_[i];
        }
        std::array<int, Dim> stopped;
        if (guard && limit_to_walls<Dim>(faces_, p_.x[i], d, stopped)) {
            ++limited;
            for (int k = 0; k < Dim; ++k)  // the wall-ward velocity goes with the displacement
                if (stopped[k] * v_half[k] > 0.0) v_half[k] = 0.0;
        }
        v_half_[i] = v_half;
        p_.x[i] += d;
        box_.wrap(p_.x[i]);
        T_old_[i] = p_.T[i];
        rho_old_[i] = p_.rho[i];
        dTdt_old_[i] = p_.dTdt[i];
        drhodt_old_[i] = p_.drhodt[i];
        p_.T[i] += p_.dTdt[i] * dt;           // predicted for the force evaluation
        p_.rho[i] += p_.drhodt[i] * dt;
        p_.v[i] = v_half_[i] + p_.a[i] * (0.5 * dt);
    }
    ++steps_since_build_;
    const double rate_old = thermal_rate_;
    evaluate();
    // The trapezoid rule of the T update below (the first step after a restart has only the new rate).
    thermal_integrated_ += 0.5 * ((thermal_rate_known_ ? rate_old : thermal_rate_) + thermal_rate_) * dt;
    thermal_rate_known_ = true;
#pragma omp parallel for schedule(dynamic, parallel::light_chunk) if (parallel::split_light(n))
    for (Index i = 0; i < n; ++i) {
        p_.v[i] = v_half_[i] + p_.a[i] * (0.5 * dt);
        p_.T[i] = T_old_[i] + 0.5 * (dTdt_old_[i] + p_.dTdt[i]) * dt;
        if (continuity_density()) p_.rho[i] = rho_old_[i] + 0.5 * (drhodt_old_[i] + p_.drhodt[i]) * dt;
    }
    if (continuity_density() && sc_.numerics.pressure_floor > 0.0) hold_floor_density();
    if (closed_volume_ > 0.0) keep_closed_volume();
    time_ += dt;
    ++step_;
    wall_limited_ = limited;
    check_finite();
    check_walls();
}

template <int Dim>
void Simulation<Dim>::check_finite() const {
    const auto n = static_cast<Index>(p_.n_fluid);
    Index bad = n;
#pragma omp parallel for reduction(min : bad) schedule(dynamic, parallel::light_chunk) if (parallel::split_light(n))
    for (Index i = 0; i < n; ++i) {
        bool ok = std::isfinite(p_.T[i]) && p_.T[i] > 0.0 && std::isfinite(p_.rho[i]) && p_.rho[i] > 0.0 &&
                  std::isfinite(p_.P[i]);
        for (int k = 0; k < Dim; ++k) ok = ok && std::isfinite(p_.x[i][k]) && std::isfinite(p_.v[i][k]);
        if (!ok) bad = std::min(bad, i);
    }
    if (bad < n)
        throw SimulationError("non-finite", "non-finite or non-physical state at step " + std::to_string(step_) +
                                                ": " + particle_state(static_cast<std::size_t>(bad), p_.rho[bad],
                                                                      p_.T[bad], p_.P[bad]));
}

template <int Dim>
Diagnostics Simulation<Dim>::diagnostics() const {
    Diagnostics d;
    d.time = time_;
    d.step = step_;
    d.iterations = iterations_;
    d.wall_limited = wall_limited_;
    const std::size_t n = p_.n_fluid;
    const auto nn = static_cast<Index>(n);
    // The last bits of these sums depend on the thread count (parallel/loops.hpp); the state never does.
    const FluidTotals t = parallel::block_sum<FluidTotals>(nn, parallel::split_light(nn), [&](Index i, FluidTotals& a) {
        const double v2 = norm2(p_.v[i]);
        a.ke += 0.5 * p_.m[i] * v2;
        a.pe -= p_.m[i] * dot(gravity_, p_.x[i]);
        a.vmax = std::max(a.vmax, std::sqrt(v2));
        if (p_.cs[i] > 0.0) a.mach = std::max(a.mach, std::sqrt(v2) / p_.cs[i]);
        a.psum += p_.P[i];
        a.pmin = std::min(a.pmin, p_.P[i]);
        a.pmax = std::max(a.pmax, p_.P[i]);
        a.mx += p_.m[i] * p_.v[i][0];
        a.my += p_.m[i] * p_.v[i][1];
        if constexpr (Dim == 3) a.mz += p_.m[i] * p_.v[i][2];
    });
    const double ke = t.ke, pe = t.pe, vmax = t.vmax, mach = t.mach, psum = t.psum, pmin = t.pmin, pmax = t.pmax;
    const double mom[3] = {t.mx, t.my, t.mz};
    d.kinetic = ke;
    d.thermal = thermal_energy();
    d.thermal_integrated = thermal_integrated_;
    d.potential = pe;
    d.total = ke + d.thermal + pe;
    d.max_v = vmax;
    d.max_mach = mach;
    if (n > 0) {
        d.p_min = pmin;
        d.p_max = pmax;
        d.p_mean = psum / static_cast<double>(n);
        const double mean = d.p_mean;  // two-pass: the spread is many orders below the mean pressure
        const double var = parallel::block_sum<double>(nn, parallel::split_light(nn), [&](Index i, double& v) {
            v += (p_.P[i] - mean) * (p_.P[i] - mean);
        });
        d.p_std = std::sqrt(var / static_cast<double>(n));
    }
    for (int k = 0; k < 3; ++k) d.momentum[k] = mom[k];
    return d;
}

template Box<2> make_box(const Scenario&);
template Box<3> make_box(const Scenario&);
template class Simulation<2>;
template class Simulation<3>;

}  // namespace disph
