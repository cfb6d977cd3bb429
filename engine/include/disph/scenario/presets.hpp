// The accuracy presets of /numerics/preset: defaults for the resolution factor, kernel, h_factor and CFL factor.
#pragma once

#include "disph/kernels/kernel.hpp"

#include <array>
#include <string_view>

namespace disph {

struct Preset {
    std::string_view name;
    double resolution_factor;     // multiplies every region's spacing (2 = half the particles per axis)
    kernels::KernelType kernel;
    double h_factor;
    double cfl;
};

// One line per preset: the points chosen from the measured fronts of the accuracy sweep (docs/accuracy.md,
// bench/accuracy/presets.json). docs/presets.md and the schema's description of /numerics/preset list the
// same values; unit tests fail when either, or presets.json, disagrees.
inline constexpr std::array<Preset, 3> presets{{
    {"draft", 2.0, kernels::KernelType::wendland_c2, 1.6, 0.5},
    {"standard", 1.0, kernels::KernelType::wendland_c2, 1.6, 0.25},
    {"fine", 0.5, kernels::KernelType::wendland_c2, 1.6, 0.25},
}};

// The preset spelled `name`, or nullptr.
constexpr const Preset* find_preset(std::string_view name) {
    for (const auto& p : presets)
        if (p.name == name) return &p;
    return nullptr;
}

}  // namespace disph
