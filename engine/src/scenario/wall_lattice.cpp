// The lattice of the wall particles and its points behind the wall faces.
#include "disph/scenario/wall_lattice.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace disph {
namespace {

bool is_wall(const SideSpec& s) { return s.type == SideSpec::Type::wall; }

bool any_wall(const Scenario& s) {
    for (int k = 0; k < s.dimension; ++k) {
        const auto& b = s.boundaries[static_cast<std::size_t>(k)];
        if (is_wall(b.lower) || is_wall(b.upper)) return true;
    }
    return false;
}

double point_volume(int dim, const WallLattice& w) {
    return lattice_volume(dim, w.lattice, w.spacing) * w.stretch[0] * w.stretch[1] * w.stretch[2];
}

// Whether two lattices of the same type, spacing and stretch coincide: their anchors differ by whole periods.
bool same_points(const Scenario& s, const WallLattice& w, const std::array<double, 3>& anchor) {
    for (int k = 0; k < s.dimension; ++k) {
        const auto K = static_cast<std::size_t>(k);
        const double offset = std::abs(anchor[K] - w.anchor[K]);
        if (offset > 1e-12 * w.spacing && !is_multiple(offset, lattice_period(s.dimension, w.lattice, w.spacing, k) * w.stretch[K]))
            return false;
    }
    return true;
}

// The lattice every region shares, if there is one that can continue into the walls.
bool shared_region_lattice(const Scenario& s, WallLattice& w) {
    const RegionSpec& first = s.regions.front();
    if (first.lattice == Lattice::relaxed) return false;
    w.lattice = first.lattice;
    w.spacing = first.spacing;
    w.stretch = region_stretch(s, first);
    w.anchor = region_anchor(s, first);
    for (const auto& r : s.regions)
        if (r.lattice != w.lattice || r.spacing != w.spacing || region_stretch(s, r) != w.stretch ||
            !same_points(s, w, region_anchor(s, r)))
            return false;
    // Along a periodic axis the walls' rows must tile the period as the fluid's do.
    for (int k = 0; k < s.dimension; ++k) {
        const auto K = static_cast<std::size_t>(k);
        if (s.boundaries[K].lower.type == SideSpec::Type::periodic &&
            !is_multiple(s.domain_max[K] - s.domain_min[K], lattice_period(s.dimension, w.lattice, w.spacing, k) * w.stretch[K]))
            return false;
    }
    return true;
}

// How many lattice indices along one axis lattice_points visits for [lo, hi) (its index range), at most.
double indices_covering(double lo, double hi, double step) { return std::ceil((hi - lo) / step) + 6.0; }

// The box a wall slab covers: behind face `side` of axis k; inside the domain along the axes before k (a point
// behind several faces belongs to the slab of its first such axis) and through the layers along the axes after.
std::array<std::array<double, 3>, 2> slab(const Scenario& s, const WallLattice& w, int k, int side) {
    std::array<double, 3> lo{}, hi{};
    for (int j = 0; j < s.dimension; ++j) {
        const auto J = static_cast<std::size_t>(j);
        lo[J] = s.domain_min[J] - (j > k ? w.depth[J][0] : 0.0);
        hi[J] = s.domain_max[J] + (j > k ? w.depth[J][1] : 0.0);
    }
    const auto K = static_cast<std::size_t>(k);
    if (side == 0) {
        hi[K] = s.domain_min[K];
        lo[K] = s.domain_min[K] - w.depth[K][0];
    } else {
        lo[K] = s.domain_max[K];
        hi[K] = s.domain_max[K] + w.depth[K][1];
    }
    return {lo, hi};
}

// Calls f(lo, hi) for the slab behind every wall face.
template <class F>
void for_each_slab(const Scenario& s, const WallLattice& w, F&& f) {
    for (int k = 0; k < s.dimension; ++k)
        for (int side = 0; side < 2; ++side)
            if (w.depth[static_cast<std::size_t>(k)][static_cast<std::size_t>(side)] > 0.0) {
                const auto [lo, hi] = slab(s, w, k, side);
                f(lo, hi);
            }
}

}  // namespace

double WallLattice::mean_spacing(int dim) const {
    return lattice_mean_spacing(dim, lattice, spacing, point_volume(dim, *this));
}

WallLattice wall_lattice(const Scenario& s, double spacing_hint, double h_max_hint) {
    WallLattice w;
    if (!any_wall(s)) return w;
    if (s.regions.empty() || !shared_region_lattice(s, w)) {
        w = WallLattice{};
        w.spacing = s.initial_conditions && s.initial_conditions->wall_spacing ? *s.initial_conditions->wall_spacing
                                                                                : spacing_hint;
        if (!s.regions.empty()) {
            w.spacing = std::numeric_limits<double>::infinity();
            for (const auto& r : s.regions) w.spacing = std::min(w.spacing, r.spacing);
        }
        w.anchor = s.domain_min;
        for (int k = 0; k < s.dimension; ++k) {
            const auto K = static_cast<std::size_t>(k);
            const double cells = (s.domain_max[K] - s.domain_min[K]) / w.spacing;
            if (s.boundaries[K].lower.type == SideSpec::Type::periodic && std::abs(cells - std::round(cells)) > 1e-6 * cells)
                throw SpecError("/domain", "the period along axis " + std::to_string(k) +
                                               " must be a multiple of the wall spacing " + std::to_string(w.spacing));
        }
    }
    // Deep enough for the kernel support of the widest fluid particle: h = h_factor × its mean spacing.
    double h_max = std::max(h_max_hint, s.numerics.h_factor * w.mean_spacing(s.dimension));
    for (const auto& r : s.regions) {
        const LatticeStretch st = region_stretch(s, r);
        const double V = lattice_volume(s.dimension, r.lattice, r.spacing) * st[0] * st[1] * st[2];
        h_max = std::max(h_max, s.numerics.h_factor * lattice_mean_spacing(s.dimension, r.lattice, r.spacing, V));
    }
    const double auto_layers = std::ceil(2.0 * h_max / w.spacing - 1e-9);
    for (int k = 0; k < s.dimension; ++k) {
        const auto K = static_cast<std::size_t>(k);
        const auto& b = s.boundaries[K];
        auto depth = [&](const SideSpec& side) {
            return is_wall(side) ? (side.layers > 0 ? side.layers : auto_layers) * w.spacing : 0.0;
        };
        w.depth[K] = {depth(b.lower), depth(b.upper)};
    }
    return w;
}

double wall_points_visited(const Scenario& s, const WallLattice& w) {
    double visited = 0.0;
    for_each_slab(s, w, [&](const std::array<double, 3>& lo, const std::array<double, 3>& hi) {
        double points = 1.0;
        for (int j = 0; j < s.dimension; ++j) {
            const auto J = static_cast<std::size_t>(j);
            points *= indices_covering(lo[J], hi[J], lattice_step(w.lattice, j, w.spacing) * w.stretch[J]);
        }
        visited += points;
    });
    return visited;
}

template <int Dim, class F>
void for_each_wall_point(const Scenario& s, const WallLattice& w, F&& f) {
    for_each_slab(s, w, [&](const std::array<double, 3>& lo, const std::array<double, 3>& hi) {
        for_each_lattice_point<Dim>(w.lattice, w.spacing, vec<Dim>(w.anchor), vec<Dim>(lo), vec<Dim>(hi), w.stretch, f);
    });
}

template <int Dim>
std::vector<Vec<Dim>> wall_points(const Scenario& s, const WallLattice& w) {
    std::vector<Vec<Dim>> points;
    for_each_wall_point<Dim>(s, w, [&](const Vec<Dim>& p) { points.push_back(p); });
    return points;
}

double wall_point_count(const Scenario& s, const WallLattice& w) {
    double n = 0.0;
    auto count = [&](const auto&) { n += 1.0; };
    if (s.dimension == 2)
        for_each_wall_point<2>(s, w, count);
    else
        for_each_wall_point<3>(s, w, count);
    return n;
}

template std::vector<Vec<2>> wall_points<2>(const Scenario&, const WallLattice&);
template std::vector<Vec<3>> wall_points<3>(const Scenario&, const WallLattice&);

}  // namespace disph
