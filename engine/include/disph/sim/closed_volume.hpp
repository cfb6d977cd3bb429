// A fluid that fills a domain closed on every side (walls or periodic axes) keeps the domain's volume for
// all time, so Σ m_i/ρ_i of the continuity schemes is an invariant of the continuum (docs/physics.md,
// "Closed containers keep their volume"). The discrete continuity equation keeps it to the accuracy of its
// kernel sums while particles move with the flow, but drifts steadily once they are also shifted, so with
// particle shifting one common factor on all densities holds the sum at its initial value after every step.
#pragma once

#include "disph/core/box.hpp"
#include "disph/scenario/scenario.hpp"

namespace disph {

// The fluid counts as filling the domain if its volume is at least this fraction of the domain's: the
// lattice leaves a strip of at most half a spacing at the walls, a free surface leaves far more.
inline constexpr double closed_fill_fraction = 0.99;

// The volume the fluid keeps: fluid_volume if every side of the domain is a wall or periodic and the fluid
// fills it, else 0 (no constraint).
template <int Dim>
double closed_domain_volume(const Scenario& sc, const Box<Dim>& box, double fluid_volume) {
    double domain = 1.0;
    for (int k = 0; k < Dim; ++k) {
        const auto& b = sc.boundaries[static_cast<std::size_t>(k)];
        for (const SideSpec* side : {&b.lower, &b.upper})
            if (side->type == SideSpec::Type::free_surface) return 0.0;
        domain *= box.hi[k] - box.lo[k];
    }
    return fluid_volume >= closed_fill_fraction * domain ? fluid_volume : 0.0;
}

}  // namespace disph
