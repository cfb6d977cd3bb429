// A relaxed start: jitter, then shifting iterations in a uniform number-density field (scenario/relaxation.hpp).
#include "disph/scenario/relaxation.hpp"

#include "disph/hydro/shifting_kern.hpp"
#include "disph/neighbors/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace disph {
namespace {

// A uniform number in [-1, 1) from the 53 high bits of a 64-bit Mersenne twister (the same on every platform).
double symmetric_unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1p-52 - 1.0; }

// Points and their mirror images across the wall faces within one support of them (corners mirrored twice).
template <int Dim>
std::vector<Vec<Dim>> with_ghosts(const std::vector<Vec<Dim>>& points, const RelaxationSetup<Dim>& s, double support) {
    std::vector<Vec<Dim>> all = points;
    for (int k = 0; k < Dim; ++k) {
        const std::size_t n = all.size();  // images of images give the corners
        for (std::size_t i = 0; i < n; ++i) {
            const Vec<Dim> p = all[i];
            if (s.mirror[k][0] && p[k] - s.box.lo[k] < support) {
                Vec<Dim> g = p;
                g[k] = 2.0 * s.box.lo[k] - p[k];
                all.push_back(g);
            }
            if (s.mirror[k][1] && s.box.hi[k] - p[k] < support) {
                Vec<Dim> g = p;
                g[k] = 2.0 * s.box.hi[k] - p[k];
                all.push_back(g);
            }
        }
    }
    return all;
}

// The relaxation step: the shifting displacement with U Δt/h replaced by a fixed pseudo-time step β (2h)², β = 0.1
// damps the stiffest single-particle mode of Wendland C2 at h = 1.3 Δx by a third per iteration.
constexpr double relaxation_beta = 0.1;
constexpr double relaxation_tolerance = 1e-4;  // stop once no point moves more than this × Δx

}  // namespace

template <int Dim>
RelaxationReport relax_points(std::vector<Vec<Dim>>& points, const std::vector<char>& movable,
                              const std::function<bool(std::size_t, const Vec<Dim>&)>& keep, const RelaxationSetup<Dim>& s) {
    const std::size_t n = points.size();
    std::mt19937_64 rng(s.seed);
    for (std::size_t i = 0; i < n; ++i) {
        if (!movable[i]) continue;
        Vec<Dim> p = points[i];
        for (int k = 0; k < Dim; ++k) p[k] += 0.25 * s.dx * symmetric_unit(rng);
        s.box.wrap(p);
        if (keep(i, p)) points[i] = p;
    }
    const double h = s.h_factor * s.dx;
    const double support = kernels::CubicSpline<Dim>::support_factor * h;
    const double dV = std::pow(s.dx, Dim);
    RelaxationReport report;
    for (int it = 0; it < s.iterations; ++it) {
        const std::vector<Vec<Dim>> all = with_ghosts(points, s, support);
        const std::vector<double> ones(all.size(), 1.0), rho(all.size(), 1.0), mass(all.size(), dV), hs(all.size(), h);
        const std::vector<Vec<Dim>> zero(all.size());
        CellList<Dim> cells;
        cells.build(s.box, all, 0, all.size(), support);
        std::vector<Vec<Dim>> move(n);
        kernels::with_kernel<Dim>(s.kernel, [&](auto K) {
            using Kernel = decltype(K);
            const hydro::ShiftView<Dim> f{all.data(), zero.data(), mass.data(), rho.data(), ones.data(), hs.data(), s.h_factor};
#pragma omp parallel for schedule(dynamic, 256)
            for (std::size_t i = 0; i < n; ++i) {
                if (!movable[i]) continue;
                std::vector<Index> js;
                cells.for_each_within(points[i], support, [&](Index j) {
                    if (static_cast<std::size_t>(j) != i) js.push_back(j);
                });
                const auto sums = hydro::shift_sums<Dim, Kernel>(static_cast<Index>(i), js, f, s.box);
                move[i] = hydro::shift_displacement<Dim>(sums, relaxation_beta * 4.0 * h * h, s.dx);
            }
        });
        double largest = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            if (!movable[i]) continue;
            Vec<Dim> p = points[i] + move[i];
            s.box.wrap(p);
            if (!keep(i, p)) continue;
            largest = std::max(largest, norm(move[i]));
            points[i] = p;
        }
        report.iterations = it + 1;
        report.last_max_move = largest;
        if (largest < relaxation_tolerance * s.dx) break;
    }
    return report;
}

template RelaxationReport relax_points<2>(std::vector<Vec<2>>&, const std::vector<char>&,
                                          const std::function<bool(std::size_t, const Vec<2>&)>&, const RelaxationSetup<2>&);
template RelaxationReport relax_points<3>(std::vector<Vec<3>>&, const std::vector<char>&,
                                          const std::function<bool(std::size_t, const Vec<3>&)>&, const RelaxationSetup<3>&);

}  // namespace disph
