// The two viscous operators against the continuum (docs/physics.md, "Full-stress viscosity"):
// for v = (sin k_y y, 0, …) and η = η0 (1 + ½ sin k_x x) (ρ = 1, ∇·v = 0) the Navier–Stokes stress gives
//   a_x = η ∂²_y v_x = −k_y² η sin k_y y,   a_y = ∂_x η ∂_y v_x = ½ η0 k_x k_y cos k_x x cos k_y y,
// while the Morris operator ∇·(η∇v) has the same a_x and a_y = 0: the ∇η·(∇v)ᵀ term it drops.
// The central full-stress form needs the kernel's 4th moment to be isotropic, Σ ΔV F x_a x_b x_c x_d / r²
// ∝ δ_ab δ_cd + δ_ac δ_bd + δ_ad δ_bc: true on the hexagonal lattice (6-fold symmetry), not on the square
// one, where at h = 1.3 Δx the mixed moment is 0.83 of the isotropic value (17 % error, any Δx).
#include "disph/hydro/drivers.hpp"
#include "disph/kernels/kernel.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

using namespace disph;
using hydro::ViscousOperator;

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;
constexpr double eta0 = 3.0;

enum class Arrangement { square, hexagonal, face_centred };

template <int Dim>
struct Lattice {
    Box<Dim> box;
    Particles<Dim> p;
    std::vector<double> eta, k, moment;
    std::vector<std::uint8_t> isothermal;
    NeighborList<Dim> nl;
    double kx = 0, ky = 0;  // wavenumbers of η(x) and v_x(y): one period across the box
};

// Sites of a periodic lattice with about n particles along x; the box is sized to hold whole cells.
template <int Dim>
std::vector<Vec<Dim>> sites(Arrangement arrangement, int n, Box<Dim>& box, double& volume) {
    std::vector<Vec<Dim>> x;
    for (int a = 0; a < Dim; ++a) { box.lo[a] = 0; box.hi[a] = 1; box.periodic[a] = true; }
    const double dx = 1.0 / n;
    if (arrangement == Arrangement::hexagonal) {  // 2-D: rows √3/2 Δx apart, every other row shifted Δx/2
        const int rows = 2 * static_cast<int>(std::lround(n / std::sqrt(3.0)));
        box.hi[1] = rows * std::sqrt(3.0) / 2 * dx;
        for (int j = 0; j < rows; ++j)
            for (int i = 0; i < n; ++i) x.push_back(Vec<Dim>{{(i + 0.5 + 0.5 * (j % 2)) * dx, (j + 0.5) * std::sqrt(3.0) / 2 * dx}});
        volume = std::sqrt(3.0) / 2 * dx * dx;
    } else if (arrangement == Arrangement::face_centred) {  // 3-D: n/2 cubic cells of side 2Δx, 4 sites each
        static_assert(Dim == 3 || Dim == 2);
        if constexpr (Dim == 3) {
            const int cells = n / 2;
            const double a = 1.0 / cells;
            const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
            for (int i = 0; i < cells; ++i)
                for (int j = 0; j < cells; ++j)
                    for (int l = 0; l < cells; ++l)
                        for (const auto& b : basis)
                            x.push_back(Vec<Dim>{{(i + b[0] + 0.25) * a, (j + b[1] + 0.25) * a, (l + b[2] + 0.25) * a}});
            volume = a * a * a / 4;
        }
    } else {
        std::size_t total = 1;
        for (int a = 0; a < Dim; ++a) total *= static_cast<std::size_t>(n);
        for (std::size_t i = 0; i < total; ++i) {
            Vec<Dim> xi;
            std::size_t rest = i;
            for (int a = 0; a < Dim; ++a) {
                xi[a] = (static_cast<double>(rest % static_cast<std::size_t>(n)) + 0.5) * dx;
                rest /= static_cast<std::size_t>(n);
            }
            x.push_back(xi);
        }
        volume = std::pow(dx, Dim);
    }
    return x;
}

// The lattice with ρ = 1, h = 1.3 × (volume per particle)^(1/D), the velocity and viscosity fields set.
template <int Dim>
Lattice<Dim> lattice(Arrangement arrangement, int n) {
    Lattice<Dim> s;
    double volume = 0;
    const std::vector<Vec<Dim>> x = sites<Dim>(arrangement, n, s.box, volume);
    s.kx = two_pi / s.box.length(0);
    s.ky = two_pi / s.box.length(1);
    s.p.resize(x.size());
    s.p.n_fluid = x.size();
    for (std::size_t i = 0; i < x.size(); ++i) {
        s.p.x[i] = x[i];
        s.p.v[i] = Vec<Dim>{};
        s.p.v[i][0] = std::sin(s.ky * x[i][1]);
        s.p.m[i] = volume;
        s.p.rho[i] = 1.0;
        s.p.h[i] = 1.3 * std::pow(volume, 1.0 / Dim);
        s.p.T[i] = 1.0;
        s.eta.push_back(eta0 * (1.0 + 0.5 * std::sin(s.kx * x[i][0])));
        s.k.push_back(0.0);
    }
    s.moment.assign(x.size(), 1.0);
    s.nl.build(s.box, s.p.x, s.p.h, s.p.n_fluid, 2.0);
    return s;
}

template <int Dim, ViscousOperator Op>
void viscous_accelerations(Lattice<Dim>& s) {
    using Kernel = kernels::WendlandC2<Dim>;
    for (auto& a : s.p.a) a = Vec<Dim>{};
    std::vector<double> heat(s.p.n_fluid);
    hydro::laplacian_moment_pass<Dim, Kernel>(s.p, s.nl, s.box, s.moment);
    const hydro::TransportView<Dim> f{s.p.x.data(), s.p.v.data(), s.p.m.data(), s.p.rho.data(), s.p.h.data(),
                                      s.p.T.data(), s.eta.data(), s.k.data(), s.isothermal.data(),
                                      s.moment.data(), s.p.n_fluid};
    hydro::transport_pass<Dim, Kernel, Op, false>(s.p, s.nl, s.box, f, heat);
}

struct Errors {
    double along;   // RMS error of a_x over the RMS of the exact a_x
    double across;  // RMS error of a_y over the RMS of the exact full-stress a_y
};

// Errors of the operator `Op` against the Navier–Stokes answer, or against Morris' own (a_y = 0).
template <int Dim, ViscousOperator Op>
Errors errors(Arrangement arrangement, int n, bool against_full_stress) {
    Lattice<Dim> s = lattice<Dim>(arrangement, n);
    viscous_accelerations<Dim, Op>(s);
    double ex = 0, nx = 0, ey = 0, ny = 0;
    for (std::size_t i = 0; i < s.p.n_fluid; ++i) {
        const double x = s.p.x[i][0], y = s.p.x[i][1];
        const double ax = -s.ky * s.ky * eta0 * (1.0 + 0.5 * std::sin(s.kx * x)) * std::sin(s.ky * y);
        const double ay_full = 0.5 * eta0 * s.kx * s.ky * std::cos(s.kx * x) * std::cos(s.ky * y);
        const double ay = against_full_stress ? ay_full : 0.0;
        ex += std::pow(s.p.a[i][0] - ax, 2);
        nx += ax * ax;
        ey += std::pow(s.p.a[i][1] - ay, 2);
        ny += ay_full * ay_full;
    }
    return {std::sqrt(ex / nx), std::sqrt(ey / ny)};
}

template <int Dim>
void check_operators(Arrangement arrangement, const std::vector<int>& ns, double full_tolerance) {
    std::vector<Errors> full;
    for (const int n : ns) {
        full.push_back(errors<Dim, ViscousOperator::full_stress>(arrangement, n, true));
        const Errors morris_vs_full = errors<Dim, ViscousOperator::laplacian>(arrangement, n, true);
        const Errors morris = errors<Dim, ViscousOperator::laplacian>(arrangement, n, false);
        INFO("n = " << n << ": full-stress errors a_x " << full.back().along << ", a_y " << full.back().across
                    << "; Morris a_x " << morris.along << ", a_y against Navier-Stokes " << morris_vs_full.across);
        CHECK(morris.along < 0.05);            // the normalised Laplacian: second order, a few % at 20 across
        CHECK(morris.across < 1e-10);          // Morris' a_y vanishes...
        CHECK(morris_vs_full.across > 0.95);   // ...so it misses the whole Navier–Stokes a_y, at every n
        CHECK(full.back().along < full_tolerance);
        CHECK(full.back().across < full_tolerance);
    }
    if (full_tolerance <= 0.05)  // where the 4th moment is isotropic the error is a second-order one
        for (std::size_t l = 1; l < ns.size(); ++l) {
            const double order = std::log(full[l - 1].across / full[l].across) / std::log(2.0);
            INFO("order " << order << " between n = " << ns[l - 1] << " and " << ns[l]);
            CHECK(order > 1.5);
        }
}

}  // namespace

TEST_CASE("Full-stress viscosity converges to the Navier-Stokes stress on the hexagonal lattice; Morris misses "
          "grad(eta).(grad v)^T", "[hydro][transport][full-stress]") {
    check_operators<2>(Arrangement::hexagonal, {20, 40, 80}, 0.05);
}

TEST_CASE("Full-stress viscosity on square and face-centred lattices: the 4th-moment anisotropy error",
          "[hydro][transport][full-stress]") {
    // Measured (docs/physics.md): 17-18 % at every n on the square lattice at h = 1.3 dx, which is the
    // mixed 4th moment 0.83 of its isotropic value; the bound asserts that size, not convergence.
    check_operators<2>(Arrangement::square, {20, 40}, 0.2);
    check_operators<3>(Arrangement::face_centred, {16, 32}, 0.2);
}

TEST_CASE("The full-stress force is central: it conserves angular momentum and a rigid rotation feels none",
          "[hydro][transport][full-stress]") {
    constexpr int Dim = 2;
    using Kernel = kernels::WendlandC2<Dim>;
    // An open (non-periodic) random cloud with random viscosities spanning three decades.
    Box<Dim> box;
    box.lo = Vec<Dim>{{0.0, 0.0}};
    box.hi = Vec<Dim>{{1.0, 1.0}};
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Particles<Dim> p;
    const std::size_t n = 600;
    p.resize(n);
    p.n_fluid = n;
    std::vector<double> eta, k(n, 0.0), moment(n, 1.0);
    std::vector<std::uint8_t> isothermal;
    for (std::size_t i = 0; i < n; ++i) {
        p.x[i] = Vec<Dim>{{u(rng), u(rng)}};
        p.m[i] = 1.0 + 0.5 * u(rng);
        p.rho[i] = 1.0 + u(rng);
        p.h[i] = 0.05 * (1.0 + 0.2 * u(rng));
        p.T[i] = 1.0;
        eta.push_back(std::pow(10.0, 3.0 * u(rng)));
    }
    NeighborList<Dim> nl;
    nl.build(box, p.x, p.h, p.n_fluid, 2.0);
    const auto torque_and_heat = [&](ViscousOperator op, double omega, double shear) {
        for (std::size_t i = 0; i < n; ++i) {
            p.v[i] = Vec<Dim>{{-omega * p.x[i][1] + shear * std::sin(7.0 * p.x[i][1]), omega * p.x[i][0]}};
            p.a[i] = Vec<Dim>{};
        }
        std::vector<double> heat(n);
        const hydro::TransportView<Dim> f{p.x.data(), p.v.data(), p.m.data(), p.rho.data(), p.h.data(), p.T.data(),
                                          eta.data(), k.data(), isothermal.data(), moment.data(), n};
        if (op == ViscousOperator::full_stress)
            hydro::transport_pass<Dim, Kernel, ViscousOperator::full_stress, false>(p, nl, box, f, heat);
        else
            hydro::transport_pass<Dim, Kernel, ViscousOperator::laplacian, false>(p, nl, box, f, heat);
        double torque = 0, scale = 0, heating = 0;
        for (std::size_t i = 0; i < n; ++i) {
            torque += p.m[i] * (p.x[i][0] * p.a[i][1] - p.x[i][1] * p.a[i][0]);
            scale += p.m[i] * norm(p.x[i]) * norm(p.a[i]);
            heating += heat[i];
        }
        return std::tuple{torque, scale, heating};
    };
    {   // A general flow: the central force has no net torque; the Morris force has one.
        const auto [t_full, s_full, q_full] = torque_and_heat(ViscousOperator::full_stress, 0.3, 1.0);
        const auto [t_morris, s_morris, q_morris] = torque_and_heat(ViscousOperator::laplacian, 0.3, 1.0);
        CHECK(std::abs(t_full) < 1e-13 * s_full);
        CHECK(std::abs(t_morris) > 1e-3 * s_morris);
        CHECK(q_full > 0.0);
        CHECK(q_morris > 0.0);
    }
    {   // A rigid rotation: no viscous force and no heating with the full stress; Morris dissipates it.
        const auto [t_morris, s_morris, q_morris] = torque_and_heat(ViscousOperator::laplacian, 0.3, 0.0);
        CHECK(q_morris > 0.0);
        double a_morris = 0;
        for (std::size_t i = 0; i < n; ++i) a_morris = std::max(a_morris, norm(p.a[i]));
        const auto [t_full, s_full, q_full] = torque_and_heat(ViscousOperator::full_stress, 0.3, 0.0);
        double a_full = 0;
        for (std::size_t i = 0; i < n; ++i) a_full = std::max(a_full, norm(p.a[i]));
        CHECK(a_full < 1e-13 * a_morris);  // v_ij·x_ij = 0 up to round-off
        CHECK(std::abs(q_full) < 1e-13 * q_morris);
        (void)t_full, (void)s_full, (void)t_morris, (void)s_morris;
    }
}
