// Cubic, hexagonal (triangular / hcp) and face-centred (centred square / fcc) lattices.
#include "disph/scenario/lattice.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace disph {

namespace {

const double sqrt3 = std::sqrt(3.0);
const double sqrt2_3 = std::sqrt(2.0 / 3.0);

// Distances between rows (axis 1) and layers (axis 2) of the hexagonal lattice.
double hex_step(int axis, double dx) { return axis == 0 ? dx : axis == 1 ? 0.5 * sqrt3 * dx : sqrt2_3 * dx; }

// The face-centred lattice is the cubic one of step dx/sqrt(2) with the points of odd index sum left out.
double fc_step(double dx) { return dx / std::sqrt(2.0); }


bool odd(long i) { return (i % 2 + 2) % 2 == 1; }

template <int Dim>
bool inside(const Vec<Dim>& p, const Vec<Dim>& lo, const Vec<Dim>& hi) {
    for (int k = 0; k < Dim; ++k)
        if (p[k] < lo[k] || p[k] >= hi[k]) return false;
    return true;
}

// Index range [first, last] of steps whose points (origin + (i + offset) step, offset in [0, 1.5)) may fall in [lo, hi).
std::pair<long, long> index_range(double origin, double step, double lo, double hi) {
    return {static_cast<long>(std::floor((lo - origin) / step)) - 2, static_cast<long>(std::ceil((hi - origin) / step)) + 1};
}

}  // namespace

double lattice_step(Lattice lattice, int axis, double dx) {
    switch (lattice) {
        case Lattice::cubic:
        case Lattice::relaxed: return dx;
        case Lattice::hexagonal: return hex_step(axis, dx);
        case Lattice::face_centred: return fc_step(dx);
    }
    return dx;
}

double lattice_volume(int dim, Lattice lattice, double dx) {
    if (lattice == Lattice::cubic || lattice == Lattice::relaxed) return dim == 2 ? dx * dx : dx * dx * dx;
    if (lattice == Lattice::face_centred && dim == 2) return dx * dx;  // 2 points per cell of side dx sqrt(2)
    return dim == 2 ? 0.5 * sqrt3 * dx * dx : dx * dx * dx / std::sqrt(2.0);  // hcp and fcc pack alike
}

double lattice_period(int dim, Lattice lattice, double dx, int axis) {
    if (axis < 0 || axis >= dim) throw std::invalid_argument("lattice_period: axis out of range");
    if (lattice == Lattice::face_centred) return 2.0 * fc_step(dx);  // the cube edge dx sqrt(2)
    if (lattice == Lattice::cubic || lattice == Lattice::relaxed || axis == 0) return dx;
    return 2.0 * hex_step(axis, dx);  // alternate rows and layers are shifted, so the period is two of them
}

bool is_multiple(double length, double period) {
    const double n = length / period;
    return std::round(n) >= 1.0 && std::abs(n - std::round(n)) <= 1e-9 * std::max(1.0, n);
}

bool periodic_span(const Scenario& s, const ShapeSpec& shape, int k) {
    const auto K = static_cast<std::size_t>(k);
    if (s.boundaries[K].lower.type != SideSpec::Type::periodic) return false;
    const double tol = 1e-9 * (s.domain_max[K] - s.domain_min[K]);
    switch (shape.type) {
        case ShapeSpec::Type::box:
            return std::abs(shape.min[K] - s.domain_min[K]) <= tol && std::abs(shape.max[K] - s.domain_max[K]) <= tol;
        case ShapeSpec::Type::sphere: return false;
        case ShapeSpec::Type::layer:
            if (k != s.dimension - 1) return true;
            return !shape.bottom.is_expression() && !shape.top.is_expression() &&
                   shape.bottom.value <= s.domain_min[K] + tol && shape.top.value >= s.domain_max[K] - tol;
    }
    return false;
}

LatticeStretch region_stretch(const Scenario& s, const RegionSpec& r) {
    LatticeStretch stretch{1.0, 1.0, 1.0};
    if (r.lattice != Lattice::hexagonal) return stretch;
    for (int k = 1; k < s.dimension; ++k) {
        const auto K = static_cast<std::size_t>(k);
        if (periodic_span(s, r.shape, k))
            stretch[K] = tiling_stretch(s.domain_max[K] - s.domain_min[K], lattice_period(s.dimension, r.lattice, r.spacing, k));
    }
    return stretch;
}

double tiling_stretch(double length, double period) {
    const double n = std::max(1.0, std::round(length / period));
    return length / (n * period);
}

template <int Dim>
std::vector<Vec<Dim>> lattice_points(Lattice lattice, double dx, const Vec<Dim>& origin, const Vec<Dim>& lo,
                                     const Vec<Dim>& hi, const LatticeStretch& stretch) {
    if (!(dx > 0.0)) throw std::invalid_argument("lattice_points: spacing must be positive");
    std::vector<Vec<Dim>> points;
    std::array<std::pair<long, long>, 3> range{};
    for (int k = 0; k < Dim; ++k) {
        const double step = lattice_step(lattice, k, dx) * stretch[static_cast<std::size_t>(k)];
        range[static_cast<std::size_t>(k)] = index_range(origin[k], step, lo[k], hi[k]);
    }
    const auto [l0, l1] = Dim == 3 ? range[2] : std::pair<long, long>{0, 0};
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
                    const double dy = hex_step(1, dx) * stretch[1];
                    const bool b_layer = Dim == 3 && odd(l);  // hcp: B layers sit over the centroids of A triangles
                    p[0] += (static_cast<double>(i) + (odd(j) ? 0.75 : 0.25) + (b_layer ? 0.5 : 0.0)) * dx;
                    p[1] += (static_cast<double>(j) + 0.5 + (b_layer ? 1.0 / 3.0 : 0.0)) * dy;
                    if constexpr (Dim == 3) p[2] += (static_cast<double>(l) + 0.5) * hex_step(2, dx) * stretch[2];
                }
                if (inside(p, lo, hi)) points.push_back(p);
            }
        }
    }
    return points;
}

template std::vector<Vec<2>> lattice_points<2>(Lattice, double, const Vec<2>&, const Vec<2>&, const Vec<2>&,
                                               const LatticeStretch&);
template std::vector<Vec<3>> lattice_points<3>(Lattice, double, const Vec<3>&, const Vec<3>&, const Vec<3>&,
                                               const LatticeStretch&);

}  // namespace disph
