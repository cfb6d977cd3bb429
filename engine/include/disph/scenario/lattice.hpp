// Particle lattices that fill axis-aligned boxes: cubic, hexagonal (triangular in 2-D, hcp in 3-D) and
// face-centred (centred square in 2-D, fcc in 3-D).
//
// The spacing dx is the nearest-neighbour distance. A cubic lattice anchored at `origin` has its points
// at origin + (k + 1/2) dx, so a box [0, L] holds L/dx points per axis, the first dx/2 from each face.
// The hexagonal lattice has rows dx sqrt(3)/2 apart, alternate rows shifted by dx/2 (points at
// (i + 1/4) dx and (i + 3/4) dx), and in 3-D ABAB layers dx sqrt(2/3) apart. The face-centred lattice
// keeps the points of even index sum of the cubic lattice of step dx/sqrt(2) (anchored like the cubic
// one): a square lattice turned by 45° in 2-D (dx^2 per point), fcc in 3-D (dx^3/sqrt(2) per point);
// its period along every axis is dx sqrt(2). A relaxed region starts from the cubic lattice (relaxation.hpp).
#pragma once

#include "disph/core/vec.hpp"
#include "disph/scenario/scenario.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

namespace disph {

using Lattice = RegionSpec::Lattice;

// Volume per lattice point [m^D]: dx^D (cubic), dx^2 sqrt(3)/2 (triangular), dx^3/sqrt(2) (hcp, fcc),
// dx^2 (centred square).
double lattice_volume(int dim, Lattice lattice, double dx);

// (volume per point)^(1/D) of a lattice whose points each hold `volume` (stretch included): the spacing itself on
// the cubic lattice and the glass made from it. A particle's h is h_factor times this.
double lattice_mean_spacing(int dim, Lattice lattice, double dx, double volume);

// The distance between neighbouring rows of the lattice's points along `axis` (before a stretch): dx for the
// cubic lattice and along axis 0 of the hexagonal one, dx sqrt(3)/2 between its rows, dx sqrt(2/3) between its
// layers, dx/sqrt(2) for the face-centred one (whose points are half of that cubic lattice's).
double lattice_step(Lattice lattice, int axis, double dx);

// The smallest translation along `axis` that maps the lattice onto itself: a periodic domain must be a
// whole number of these long for the lattice to tile it.
double lattice_period(int dim, Lattice lattice, double dx, int axis);

// True when `length` is a whole number of `period`s (to a relative 1e-9).
bool is_multiple(double length, double period);

// Per-axis factors on the lattice steps: a hexagonal lattice stretches its rows (axis 1) and layers (axis 2) so
// that a periodic length L holds a whole number n = round(L/period) of periods, by L/(n period).
using LatticeStretch = std::array<double, 3>;
inline constexpr double max_hexagonal_stretch = 0.05;  // |stretch − 1| beyond this is a spec error

// The stretch that makes `period` tile `length`: L / (n period) with n = round(L / period) ≥ 1.
double tiling_stretch(double length, double period);

// Whether axis k is periodic and the region spans the whole domain along it (so its lattice must tile it).
bool periodic_span(const Scenario& s, const ShapeSpec& shape, int k);

// The stretch of a region's lattice: tiling_stretch along every periodic axis ≥ 1 it spans if hexagonal, else 1.
LatticeStretch region_stretch(const Scenario& s, const RegionSpec& r);

// The anchor of a region's lattice (the `origin` of lattice_points): a box's lower corner, the domain's lower
// corner for a layer, and for a sphere a whole number of lattice periods below its centre (so a cubic disk is
// symmetric about it).
std::array<double, 3> region_anchor(const Scenario& s, const RegionSpec& r);

namespace lattice_detail {
inline bool odd(long i) { return (i % 2 + 2) % 2 == 1; }
// Index range [first, last] of steps whose points (origin + (i + offset) step, offset in [0, 1.5)) may fall in [lo, hi).
inline std::pair<long, long> index_range(double origin, double step, double lo, double hi) {
    return {static_cast<long>(std::floor((lo - origin) / step)) - 2, static_cast<long>(std::ceil((hi - origin) / step)) + 1};
}
}  // namespace lattice_detail

// Calls f(point) for every point of the lattice anchored at `origin` that lies in the half-open box [lo, hi)
// (rows along axis 0 innermost); the volume per point is lattice_volume times the product of the stretch factors.
template <int Dim, class F>
void for_each_lattice_point(Lattice lattice, double dx, const Vec<Dim>& origin, const Vec<Dim>& lo, const Vec<Dim>& hi,
                            const LatticeStretch& stretch, F&& f) {
    using lattice_detail::odd;
    if (!(dx > 0.0)) throw std::invalid_argument("lattice points: spacing must be positive");
    std::array<std::pair<long, long>, 3> range{};
    for (int k = 0; k < Dim; ++k) {
        const double step = lattice_step(lattice, k, dx) * stretch[static_cast<std::size_t>(k)];
        range[static_cast<std::size_t>(k)] = lattice_detail::index_range(origin[k], step, lo[k], hi[k]);
    }
    const auto [l0, l1] = Dim == 3 ? range[2] : std::pair<long, long>{0, 0};
    const double dy = lattice_step(lattice, 1, dx) * stretch[1];
    for (long l = l0; l <= l1; ++l) {
        for (long j = range[1].first; j <= range[1].second; ++j) {
            for (long i = range[0].first; i <= range[0].second; ++i) {
                Vec<Dim> p = origin;
                if (lattice != Lattice::hexagonal) {
                    if (lattice == Lattice::face_centred && odd(i + j + l)) continue;
                    const double step = lattice_step(lattice, 0, dx);
                    p[0] += (static_cast<double>(i) + 0.5) * step;
                    p[1] += (static_cast<double>(j) + 0.5) * step;
                    if constexpr (Dim == 3) p[2] += (static_cast<double>(l) + 0.5) * step;
                } else {
                    const bool b_layer = Dim == 3 && odd(l);  // hcp: B layers sit over the centroids of A triangles
                    p[0] += (static_cast<double>(i) + (odd(j) ? 0.75 : 0.25) + (b_layer ? 0.5 : 0.0)) * dx;
                    p[1] += (static_cast<double>(j) + 0.5 + (b_layer ? 1.0 / 3.0 : 0.0)) * dy;
                    if constexpr (Dim == 3) p[2] += (static_cast<double>(l) + 0.5) * lattice_step(lattice, 2, dx) * stretch[2];
                }
                bool inside = true;
                for (int k = 0; k < Dim; ++k) inside = inside && p[k] >= lo[k] && p[k] < hi[k];
                if (inside) f(p);
            }
        }
    }
}

// The points for_each_lattice_point visits, in its order.
template <int Dim>
std::vector<Vec<Dim>> lattice_points(Lattice lattice, double dx, const Vec<Dim>& origin, const Vec<Dim>& lo,
                                     const Vec<Dim>& hi, const LatticeStretch& stretch = {1.0, 1.0, 1.0});

extern template std::vector<Vec<2>> lattice_points<2>(Lattice, double, const Vec<2>&, const Vec<2>&, const Vec<2>&,
                                                      const LatticeStretch&);
extern template std::vector<Vec<3>> lattice_points<3>(Lattice, double, const Vec<3>&, const Vec<3>&, const Vec<3>&,
                                                      const LatticeStretch&);

}  // namespace disph
