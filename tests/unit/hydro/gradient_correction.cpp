// The kernel-gradient correction (gradient_correction_kern.hpp): exact divergence of linear flows on a
// random arrangement, and a corrected pressure force that still conserves momentum and whose work equals
// the corrected continuity's thermal-energy change (the pairing that keeps ③ ④ energy-consistent).
#include "disph/hydro/drivers.hpp"
#include "disph/kernels/kernel.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace disph;

namespace {

using K = kernels::WendlandC2<2>;

struct Scene {
    Box<2> box;
    Particles<2> p;
    NeighborList<2> nl;
};

// 400 particles jittered by ±0.3Δx around a square lattice in a periodic unit box, random ρ and P.
Scene jittered_scene(std::uint32_t seed) {
    Scene s;
    for (int k = 0; k < 2; ++k) { s.box.lo[k] = 0; s.box.hi[k] = 1; s.box.periodic[k] = true; }
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const int n = 20;
    const double dx = 1.0 / n;
    s.p.resize(n * n);
    s.p.n_fluid = n * n;
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
            const auto i = static_cast<std::size_t>(a * n + b);
            s.p.x[i] = {{(a + 0.5 + 0.6 * (u(rng) - 0.5)) * dx, (b + 0.5 + 0.6 * (u(rng) - 0.5)) * dx}};
            s.p.v[i] = {{u(rng) - 0.5, u(rng) - 0.5}};
            s.p.rho[i] = 1.0 + 0.2 * u(rng);
            s.p.m[i] = s.p.rho[i] * dx * dx;
            s.p.h[i] = 1.3 * dx;
            s.p.P[i] = 1.0 + u(rng);
            s.p.Y[i] = s.p.P[i] * s.p.m[i] / s.p.rho[i];
            s.p.cs[i] = 1.0;
            s.p.balsara[i] = 1.0;
        }
    s.nl.build(s.box, s.p.x, s.p.h, s.p.n_fluid, 2.0);
    return s;
}

struct Corrected {
    std::vector<double> div_sum, C;
};

Corrected correct(const Scene& s, hydro::Weight w) {
    Corrected c{std::vector<double>(s.p.size()), std::vector<double>(4 * s.p.size())};
    hydro::gradient_correction_pass<2, K>(s.p, s.nl, s.box, w, c.div_sum, c.C);
    return c;
}

}  // namespace

TEST_CASE("Gradient correction: the divergence of a linear flow is exact on a jittered arrangement", "[hydro]") {
    Scene s = jittered_scene(3);
    const double A[2][2] = {{0.3, 1.1}, {-0.7, -0.5}};  // v = A x about the box centre, ∇·v = −0.2
    for (std::size_t i = 0; i < s.p.size(); ++i) {
        const Vec<2> x = s.p.x[i] - Vec<2>{{0.5, 0.5}};
        s.p.v[i] = {{A[0][0] * x[0] + A[0][1] * x[1], A[1][0] * x[0] + A[1][1] * x[1]}};
        s.p.Y[i] = s.p.m[i] / s.p.rho[i];  // x_j = ΔV_j: the sum is then the plain SPH divergence
    }
    const Corrected c = correct(s, hydro::Weight::Y);
    // Particles whose support wraps the periodic box see a jump in v; keep those 2h away from the edges.
    double worst = 0.0, worst_plain = 0.0;
    for (std::size_t i = 0; i < s.p.size(); ++i) {
        const Vec<2> x = s.p.x[i];
        if (std::min({x[0], x[1], 1 - x[0], 1 - x[1]}) < 2.0 * s.p.h[i]) continue;
        const double plain = hydro::density_sums<2, K, false>(static_cast<Index>(i), s.nl.of(static_cast<Index>(i)),
                                                                make_pair_view(s.p, hydro::Weight::Y, nullptr, nullptr),
                                                                s.box).div;
        worst = std::max(worst, std::abs(-c.div_sum[i] - (-0.2)));  // (∇·v)_i = −S_i for x = ΔV
        worst_plain = std::max(worst_plain, std::abs(-plain - (-0.2)));
    }
    CHECK(worst < 1e-12);
    CHECK(worst_plain > 1e-2);  // the plain sum is not exact here, so the check above can fail
}

TEST_CASE("Gradient-corrected pressure force conserves momentum and its work matches the corrected continuity",
          "[hydro][conservation]") {
    Scene s = jittered_scene(5);
    const Corrected c = correct(s, hydro::Weight::Y);
    std::vector<double> p_over_y2(s.p.size()), heating(s.p.size()), gradh(s.p.size(), 0.0);
    for (std::size_t i = 0; i < s.p.size(); ++i) p_over_y2[i] = 1.0 / s.p.P[i];  // ④'s factor, y = P
    hydro::force_pass<2, K, false, true>(s.p, s.nl, s.box, hydro::Weight::Y, p_over_y2, gradh, {}, Vec<2>{}, heating,
                                         c.C.data());
    Vec<2> momentum{};
    double work = 0.0, heat = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < s.p.size(); ++i) {
        momentum += s.p.a[i] * s.p.m[i];
        scale += s.p.m[i] * norm(s.p.a[i]);
        work += s.p.m[i] * dot(s.p.v[i], s.p.a[i]);
        heat += s.p.Y[i] * p_over_y2[i] * c.div_sum[i];  // −Σ P_i ΔV_i (∇·v)_i with (∇·v)_i = −(P_i/y_i²) S_i
    }
    CHECK(norm(momentum) < 1e-13 * scale);
    CHECK(std::abs(work + heat) < 1e-12 * std::abs(work));
}
