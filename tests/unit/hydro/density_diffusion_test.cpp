// Density diffusion (density_diffusion_kern.hpp): zero for a linear density on any arrangement, opposed to a
// particle-scale oscillation, no net Σ ΔV_i D_i, and no pairs across materials or with walls.
#include "disph/hydro/drivers.hpp"
#include "disph/kernels/kernel.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace disph;

namespace {

using K = kernels::WendlandC2<2>;
constexpr double h_factor = 1.3;
constexpr double delta = 0.1, c = 2.0;

// An n×n square lattice in the periodic unit box, each point moved by up to ±jitter Δx, ρ = rho(x), c_s = c.
template <class Density>
Particles<2> lattice(int n, double jitter, Density rho, Box<2>& box, NeighborList<2>& nl) {
    const double dx = 1.0 / n;
    for (int k = 0; k < 2; ++k) { box.lo[k] = 0; box.hi[k] = 1; box.periodic[k] = true; }
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Particles<2> p;
    p.resize(static_cast<std::size_t>(n * n));
    p.n_fluid = p.size();
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
            const auto i = static_cast<std::size_t>(a * n + b);
            p.x[i] = {{(a + 0.5 + jitter * u(rng)) * dx, (b + 0.5 + jitter * u(rng)) * dx}};
            p.rho[i] = rho(p.x[i], a, b);
            p.m[i] = dx * dx * p.rho[i];
            p.h[i] = h_factor * dx;
            p.cs[i] = c;
        }
    nl.build(box, p.x, p.h, p.n_fluid, 2.0);
    return p;
}

std::vector<double> rates(const Particles<2>& p, const NeighborList<2>& nl, const Box<2>& box) {
    std::vector<Vec<2>> grad(p.n_fluid);
    std::vector<double> drhodt(p.n_fluid, 0.0);
    hydro::density_diffusion_pass<2, K>(p, nl, box, delta, grad, drhodt);
    return drhodt;
}

}  // namespace

TEST_CASE("Density diffusion vanishes for a linear density on a disordered arrangement", "[hydro][density-diffusion]") {
    Box<2> box;
    NeighborList<2> nl;
    // Linear inside; the periodic wrap breaks it, so only particles two supports (5.2 Δx) from the edges count.
    const Particles<2> p = lattice(24, 0.25, [](const Vec<2>& x, int, int) { return 1.0 + 0.3 * x[0] - 0.2 * x[1]; }, box, nl);
    const std::vector<double> d = rates(p, nl, box);
    // Scale of one pair term: δ h c |∇ρ| / h = δ c |∇ρ|; the pair sums cancel it to round-off.
    const double scale = delta * c * 0.36;
    double worst = 0.0;
    std::size_t counted = 0;
    for (std::size_t i = 0; i < p.n_fluid; ++i)
        if (std::min({p.x[i][0], p.x[i][1], 1 - p.x[i][0], 1 - p.x[i][1]}) > 0.25) {
            worst = std::max(worst, std::abs(d[i]));
            ++counted;
        }
    REQUIRE(counted > 100);
    CHECK(worst < 1e-12 * scale);
}

TEST_CASE("Density diffusion opposes a particle-scale oscillation and moves no net volume", "[hydro][density-diffusion]") {
    Box<2> box;
    NeighborList<2> nl;
    constexpr double eps = 1e-3;
    const Particles<2> p =
        lattice(20, 0.0, [](const Vec<2>&, int a, int b) { return 1.0 + ((a + b) % 2 ? eps : -eps); }, box, nl);
    const std::vector<double> d = rates(p, nl, box);
    double net = 0.0, largest = 0.0;
    for (std::size_t i = 0; i < p.n_fluid; ++i) {
        CHECK(d[i] * (p.rho[i] - 1.0) < 0.0);  // every particle towards the mean
        net += p.m[i] / p.rho[i] * d[i];
        largest = std::max(largest, std::abs(d[i]));
    }
    // Σ_i ΔV_i D_i: the pair terms of i and j cancel (ψ_ij = ψ_ji, ∇_jW_ji = −∇_iW_ij, equal h and c).
    CHECK(std::abs(net) < 1e-12 * largest);
}

TEST_CASE("Density diffusion pairs neither two materials nor a fluid particle with a wall", "[hydro][density-diffusion]") {
    Box<2> box;
    NeighborList<2> nl;
    // Two materials with a density jump along x = 0.5: each is uniform, so nothing may diffuse across.
    Particles<2> p = lattice(20, 0.0, [](const Vec<2>& x, int, int) { return x[0] < 0.5 ? 1.0 : 3.0; }, box, nl);
    for (std::size_t i = 0; i < p.n_fluid; ++i) p.material[i] = p.x[i][0] < 0.5 ? 0 : 1;
    for (const double r : rates(p, nl, box)) CHECK(std::abs(r) < 1e-12);
    // The same jump in one material diffuses (the check above can fail).
    for (std::size_t i = 0; i < p.n_fluid; ++i) p.material[i] = 0;
    double largest = 0.0;
    for (const double r : rates(p, nl, box)) largest = std::max(largest, std::abs(r));
    CHECK(largest > 1e-3);
    // The particles at x ≥ 0.5 as walls (the lattice lists them last): the uniform fluid again gets nothing.
    Particles<2> q = lattice(20, 0.0, [](const Vec<2>& x, int, int) { return x[0] < 0.5 ? 1.0 : 3.0; }, box, nl);
    q.n_fluid = q.size() / 2;
    REQUIRE(q.x[q.n_fluid - 1][0] < 0.5);
    REQUIRE(q.x[q.n_fluid][0] > 0.5);
    nl.build(box, q.x, q.h, q.n_fluid, 2.0);
    for (const double r : rates(q, nl, box)) CHECK(std::abs(r) < 1e-12);
}
