// Where wall particles sit: behind every wall face, on the lattice of the fluid they bound
// (docs/physics.md, "Walls continue the fluid's lattice").
//
// When every region fills the same lattice (type, spacing, stretch, and anchors that differ by whole
// periods), the wall layers are that lattice's points beyond the faces: a fluid at rest then sees across
// each face the arrangement it has inside, and the pair sums near a wall are those of the bulk. Otherwise
// (regions on different lattices, a relaxed glass, particles read from a file) the walls are the cubic
// lattice of the smallest spacing, anchored at the domain's lower corner: Δx/2, 3Δx/2, … behind each face.
// Each wall side is `layers` spacings deep (default ceil(2 h_max / Δx): the kernel support).
#pragma once

#include "disph/core/vec.hpp"
#include "disph/scenario/lattice.hpp"
#include "disph/scenario/scenario.hpp"

#include <array>
#include <vector>

namespace disph {

struct WallLattice {
    Lattice lattice = Lattice::cubic;
    double spacing = 0.0;                  // Δx_w, the lattice's nearest-neighbour distance [m]
    LatticeStretch stretch{1.0, 1.0, 1.0};
    std::array<double, 3> anchor{};        // the `origin` of lattice_points
    std::array<std::array<double, 2>, 3> depth{};  // how far the layers reach behind the lower/upper face [m]; 0: no wall

    // (volume per point)^(1/D): the wall particles' h is h_factor times this, like a fluid particle's.
    double mean_spacing(int dim) const;
};

// The wall lattice of a scenario. The hints serve when the scenario has no regions (particles read from a file):
// the spacing is /initial_conditions/wall_spacing or else the smallest fluid h over h_factor, and the layers reach
// the support 2 h of the largest h.
WallLattice wall_lattice(const Scenario& s, double spacing_hint = 0.0, double h_max_hint = 0.0);

// An upper bound on the lattice points wall_points visits (its work), without visiting them.
double wall_points_visited(const Scenario& s, const WallLattice& w);

// How many points wall_points returns, counted without storing them (at most wall_points_visited steps).
double wall_point_count(const Scenario& s, const WallLattice& w);

// The wall lattice's points behind the wall faces of the domain, each once.
template <int Dim>
std::vector<Vec<Dim>> wall_points(const Scenario& s, const WallLattice& w);

extern template std::vector<Vec<2>> wall_points<2>(const Scenario&, const WallLattice&);
extern template std::vector<Vec<3>> wall_points<3>(const Scenario&, const WallLattice&);

}  // namespace disph
