// Particle shifting (shifting_kern.hpp): no displacement on a perfect lattice, a displaced particle is moved back,
// the first-order field changes are exact for linear fields, and the free-surface rule.
#include "disph/hydro/drivers.hpp"
#include "disph/kernels/kernel.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace disph;

namespace {

using K = kernels::WendlandC2<2>;
constexpr double h_factor = 1.3;

struct Scene {
    Box<2> box;
    Particles<2> p;
    NeighborList<2> nl;
    double dx = 0.0;
};

// An n×n square lattice in the unit box (periodic along both axes unless `open_top`, which leaves the upper
// y side as a free edge), each point moved by up to ±jitter Δx; ρ = 1 + 0.3 x − 0.2 y, T = 2 + x + 3 y, v = A x.
Scene lattice_scene(int n, double jitter, bool open_top, std::uint32_t seed) {
    Scene s;
    s.dx = 1.0 / n;
    for (int k = 0; k < 2; ++k) { s.box.lo[k] = 0; s.box.hi[k] = 1; s.box.periodic[k] = !(open_top && k == 1); }
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    s.p.resize(static_cast<std::size_t>(n * n));
    s.p.n_fluid = s.p.size();
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
            const auto i = static_cast<std::size_t>(a * n + b);
            Vec<2>& x = s.p.x[i];
            x = {{(a + 0.5 + jitter * u(rng)) * s.dx, (b + 0.5 + jitter * u(rng)) * s.dx}};
            s.p.rho[i] = 1.0 + 0.3 * x[0] - 0.2 * x[1];
            s.p.m[i] = s.dx * s.dx * s.p.rho[i];
            s.p.T[i] = 2.0 + x[0] + 3.0 * x[1];
            s.p.v[i] = {{0.4 * x[0] - 0.9 * x[1], 0.5 * x[0] + 0.1 * x[1]}};
            s.p.h[i] = h_factor * s.dx;
        }
    s.nl.build(s.box, s.p.x, s.p.h, s.p.n_fluid, 2.0);
    return s;
}

struct Shift {
    std::vector<Vec<2>> d, dv;
    std::vector<double> drho, dT;
};

Shift shift(const Scene& s, double scale_per_h) {
    Shift out{std::vector<Vec<2>>(s.p.size()), std::vector<Vec<2>>(s.p.size()), std::vector<double>(s.p.size()),
              std::vector<double>(s.p.size())};
    hydro::shifting_pass<2, K>(s.p, s.nl, s.box, h_factor, scale_per_h, {&out.d, &out.drho, &out.dT, &out.dv});
    return out;
}

bool interior(const Vec<2>& x, double margin) { return std::min({x[0], x[1], 1 - x[0], 1 - x[1]}) > margin; }

}  // namespace

TEST_CASE("Shifting: a perfect periodic lattice is not moved", "[hydro][shifting]") {
    const Scene s = lattice_scene(20, 0.0, false, 1);
    const Shift out = shift(s, 0.05);
    double worst = 0.0;
    for (const auto& d : out.d) worst = std::max(worst, norm(d));
    CHECK(worst < 1e-12 * s.dx);
}

TEST_CASE("Shifting: a displaced particle is moved back towards its lattice site", "[hydro][shifting]") {
    Scene s = lattice_scene(20, 0.0, false, 1);
    const std::size_t i = 10 * 20 + 10;
    const Vec<2> offset{{0.2 * s.dx, -0.1 * s.dx}};
    s.p.x[i] += offset;
    s.nl.build(s.box, s.p.x, s.p.h, s.p.n_fluid, 2.0);
    const Shift out = shift(s, 0.05);
    // Opposed to the offset, and shorter than it (the step must not overshoot the site).
    CHECK(dot(out.d[i], offset) < 0.0);
    CHECK(norm(out.d[i]) < norm(offset));
    CHECK(norm(out.d[i]) > 1e-3 * norm(offset));
}

TEST_CASE("Shifting: the first-order changes of rho, T and v are exact for linear fields on a jittered arrangement",
          "[hydro][shifting]") {
    // The fields above are linear, so δr·∇f with the corrected gradient is the exact change: the box is not
    // periodic for them, so particles whose support wraps are left out.
    const Scene s = lattice_scene(24, 0.3, false, 7);
    const Shift out = shift(s, 0.05);
    double worst = 0.0, moved = 0.0;
    for (std::size_t i = 0; i < s.p.size(); ++i) {
        if (!interior(s.p.x[i], 2.0 * s.p.h[i])) continue;
        const Vec<2>& d = out.d[i];
        moved = std::max(moved, norm(d));
        const double tol = 1e-9 * s.dx;
        worst = std::max({worst, std::abs(out.drho[i] - (0.3 * d[0] - 0.2 * d[1])) / tol,
                          std::abs(out.dT[i] - (d[0] + 3.0 * d[1])) / tol,
                          std::abs(out.dv[i][0] - (0.4 * d[0] - 0.9 * d[1])) / tol,
                          std::abs(out.dv[i][1] - (0.5 * d[0] + 0.1 * d[1])) / tol});
    }
    CHECK(moved > 1e-3 * s.dx);  // the jittered particles are shifted
    CHECK(worst < 1.0);
}

TEST_CASE("Shifting: at a free surface the displacement is tangential or zero", "[hydro][shifting]") {
    const Scene s = lattice_scene(20, 0.2, true, 11);
    const Shift out = shift(s, 0.05);
    const hydro::ShiftView<2> f{s.p.x.data(), s.p.v.data(), s.p.m.data(), s.p.rho.data(), s.p.T.data(), s.p.h.data(), h_factor};
    std::size_t surface = 0, inside = 0;
    double normal_inside = 0.0;
    for (std::size_t i = 0; i < s.p.size(); ++i) {
        const auto idx = static_cast<Index>(i);
        const hydro::ShiftSums<2> sums = hydro::shift_sums<2, K>(idx, s.nl.of(idx), f, s.box);
        const double lambda = hydro::smallest_eigenvalue<2>(sums.M);
        const Vec<2> n = sums.support * (1.0 / norm(sums.support));
        if (s.p.x[i][1] > 1.0 - s.dx) {  // the top row: its support is cut in half
            ++surface;
            CHECK(lambda < hydro::shifting_bulk_lambda);
            CHECK(std::abs(dot(out.d[i], n)) <= 1e-12 * s.dx);
        } else if (lambda > hydro::shifting_bulk_lambda) {
            ++inside;
            normal_inside = std::max(normal_inside, std::abs(dot(out.d[i], n)));
        }
    }
    CHECK(surface == 20);
    CHECK(inside > 200);
    CHECK(normal_inside > 1e-4 * s.dx);  // inside, the displacement is not projected
}

TEST_CASE("Shifting: the bound on one step's displacement", "[hydro][shifting]") {
    const Scene s = lattice_scene(20, 0.3, false, 5);
    const Shift out = shift(s, 1e6);  // an absurd step: every displacement is capped
    for (std::size_t i = 0; i < s.p.size(); ++i)
        CHECK(norm(out.d[i]) <= hydro::shifting_max_fraction * s.dx * (1.0 + 1e-12));
}

TEST_CASE("Shifting: smallest eigenvalue of symmetric 2x2 and 3x3 matrices", "[hydro][shifting]") {
    CHECK(hydro::smallest_eigenvalue<2>({2.0, 1.0, 1.0, 2.0}) == Approx(1.0));
    CHECK(hydro::smallest_eigenvalue<2>({0.5, 0.0, 0.0, 1.0}) == Approx(0.5));
    CHECK(hydro::smallest_eigenvalue<3>({1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0}) == Approx(1.0));
    // Eigenvalues 1, 2, 4: diag(2, 4, 1) turned by a rotation about z by 30 degrees.
    const double c = std::sqrt(3.0) / 2.0, s = 0.5;
    const double a = 2.0 * c * c + 4.0 * s * s, b = 2.0 * s * s + 4.0 * c * c, o = (4.0 - 2.0) * c * s;
    CHECK(hydro::smallest_eigenvalue<3>({a, o, 0.0, o, b, 0.0, 0.0, 0.0, 1.0}) == Approx(1.0));
    CHECK(hydro::smallest_eigenvalue<3>({a, o, 0.0, o, b, 0.0, 0.0, 0.0, 3.0}) == Approx(2.0));
}
