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

double lattice_mean_spacing(int dim, Lattice lattice, double dx, double volume) {
    if (lattice == Lattice::cubic || lattice == Lattice::relaxed) return dx;
    return dim == 2 ? std::sqrt(volume) : std::cbrt(volume);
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

std::array<double, 3> region_anchor(const Scenario& s, const RegionSpec& r) {
    switch (r.shape.type) {
        case ShapeSpec::Type::box: return r.shape.min;
        case ShapeSpec::Type::layer: return s.domain_min;
        case ShapeSpec::Type::sphere: {
            std::array<double, 3> a{};
            for (int k = 0; k < s.dimension; ++k) {
                const auto K = static_cast<std::size_t>(k);
                const double period = lattice_period(s.dimension, r.lattice, r.spacing, k);
                a[K] = r.shape.center[K] - std::ceil(r.shape.radius / period) * period;
            }
            return a;
        }
    }
    return s.domain_min;
}

double tiling_stretch(double length, double period) {
    const double n = std::max(1.0, std::round(length / period));
    return length / (n * period);
}

template <int Dim>
std::vector<Vec<Dim>> lattice_points(Lattice lattice, double dx, const Vec<Dim>& origin, const Vec<Dim>& lo,
                                     const Vec<Dim>& hi, const LatticeStretch& stretch) {
    std::vector<Vec<Dim>> points;
    for_each_lattice_point<Dim>(lattice, dx, origin, lo, hi, stretch, [&](const Vec<Dim>& p) { points.push_back(p); });
    return points;
}

template std::vector<Vec<2>> lattice_points<2>(Lattice, double, const Vec<2>&, const Vec<2>&, const Vec<2>&,
                                               const LatticeStretch&);
template std::vector<Vec<3>> lattice_points<3>(Lattice, double, const Vec<3>&, const Vec<3>&, const Vec<3>&,
                                               const LatticeStretch&);

}  // namespace disph
