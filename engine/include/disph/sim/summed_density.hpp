// The SPH density of particles that come without one: ρ_i = Σ_j m_j W(|x_i − x_j|, h_i), self term included,
// with the run's kernel, its neighbour lists and its density pass (hydro/drivers.hpp). Behind a wall face the
// fluid is continued by its mirror image, so that a lattice at rest sums to its bulk density up to the face;
// at a free surface the sum is what SPH gives there, lower than inside. A particle within reach of both walls of one
// axis (a domain less than two kernel supports across) is mirrored through the nearer only.
#pragma once

#include "disph/core/particles.hpp"
#include "disph/scenario/scenario.hpp"

#include <vector>

namespace disph {

// The density of the fluid particles of p [kg/m^3], one per fluid particle (p.m, p.h and p.x are used).
template <int Dim>
std::vector<double> summed_density(const Scenario& sc, const Particles<Dim>& p);

extern template std::vector<double> summed_density<2>(const Scenario&, const Particles<2>&);
extern template std::vector<double> summed_density<3>(const Scenario&, const Particles<3>&);

}  // namespace disph
