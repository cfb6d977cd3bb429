// Scene builders: the EOS of each material and the fluid particles that fill the scenario's regions.
#pragma once

#include "disph/core/particles.hpp"
#include "disph/eos/eos.hpp"
#include "disph/scenario/scenario.hpp"

#include <memory>
#include <string>
#include <vector>

namespace disph {

// One EOS per material, in the order of Scenario::materials. Throws SpecError at /materials/i/eos.
std::vector<std::unique_ptr<eos::Eos>> make_materials(const Scenario& s);

// Fills the regions in order with lattices of their spacing (lattice.hpp); a later region replaces the
// particles of earlier ones inside its shape. At each particle: P, T and v from the region's fields,
// rho = rho_from_PT(P, T) of its material, m = rho V (V the lattice volume per particle),
// h = h_factor V^(1/D) (= h_factor dx on a cubic lattice), material index and id 0..N-1; other fields zero.
// Throws SpecError naming the region when a field is out of range or the EOS has no density there.
// The EOS's density at (P, T); a SpecError at `pointer` (its /pressure or /temperature for a value out of
// range) naming the place `at` when there is none.
double density(const eos::Eos& eos, double P, double T, const std::string& pointer, const std::string& at);

template <int Dim>
Particles<Dim> build_fluid(const Scenario& s, const std::vector<std::unique_ptr<eos::Eos>>& eos_per_material);

extern template Particles<2> build_fluid<2>(const Scenario&, const std::vector<std::unique_ptr<eos::Eos>>&);
extern template Particles<3> build_fluid<3>(const Scenario&, const std::vector<std::unique_ptr<eos::Eos>>&);

}  // namespace disph
