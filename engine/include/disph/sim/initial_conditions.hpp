// The fluid particles of /initial_conditions (docs/initial-conditions.md). A disph snapshot comes back as it was
// written. SWIFT/GADGET initial conditions are completed from the spec: SmoothingLength turned into disph's h (half
// the kernel support) by /initial_conditions/smoothing_length, MaterialIDs mapped to the spec's materials
// (swift_materials.hpp; without MaterialIDs every particle is /initial_conditions/material, or the one material),
// Density summed with the kernel where the file has none (summed_density.hpp), and Temperature, where the file has
// none, the T at which the material's EOS gives the particle's InternalEnergy at its density.
#pragma once

#include "disph/core/particles.hpp"
#include "disph/scenario/scenario.hpp"

namespace disph {

// Throws SpecError at /initial_conditions whose message names the file, the dataset and, for a particle's
// state, the particle (its row and ParticleID): a missing required dataset, a material id that maps to no
// material, an InternalEnergy that no temperature in the EOS's range gives.
template <int Dim>
Particles<Dim> read_initial_conditions(const Scenario& sc);

extern template Particles<2> read_initial_conditions<2>(const Scenario&);
extern template Particles<3> read_initial_conditions<3>(const Scenario&);

}  // namespace disph
