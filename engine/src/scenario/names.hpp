// The spellings of the scenario's enumerations in the JSON spec (the schema's "enum" lists).
#pragma once

#include "disph/scenario/scenario.hpp"

#include <array>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace disph::detail {

template <class E, std::size_t N>
using NameTable = std::array<std::pair<E, std::string_view>, N>;

inline constexpr NameTable<Scheme, 4> scheme_names{{{Scheme::ssph, "ssph"},
                                                    {Scheme::disph_iterative, "disph-iterative"},
                                                    {Scheme::disph_smoothed, "disph-smoothed"},
                                                    {Scheme::disph_raw, "disph-raw"}}};
inline constexpr NameTable<kernels::KernelType, 4> kernel_names{{{kernels::KernelType::cubic_spline, "cubic-spline"},
                                                                 {kernels::KernelType::wendland_c2, "wendland-c2"},
                                                                 {kernels::KernelType::wendland_c4, "wendland-c4"},
                                                                 {kernels::KernelType::wendland_c6, "wendland-c6"}}};
inline constexpr NameTable<NumericsSpec::SmoothingLength, 2> smoothing_length_names{
    {{NumericsSpec::SmoothingLength::adaptive, "adaptive"}, {NumericsSpec::SmoothingLength::fixed, "fixed"}}};
inline constexpr NameTable<NumericsSpec::PressureForce, 3> pressure_force_names{
    {{NumericsSpec::PressureForce::automatic, "auto"},
     {NumericsSpec::PressureForce::absolute, "absolute"},
     {NumericsSpec::PressureForce::relative, "relative"}}};
inline constexpr NameTable<InitialConditionsSpec::SmoothingLength, 3> ic_smoothing_length_names{
    {{InitialConditionsSpec::SmoothingLength::disph, "disph"},
     {InitialConditionsSpec::SmoothingLength::swift, "swift"},
     {InitialConditionsSpec::SmoothingLength::gadget, "gadget"}}};
inline constexpr NameTable<PhysicsSpec::ViscousStress, 2> viscous_stress_names{
    {{PhysicsSpec::ViscousStress::laplacian, "laplacian"}, {PhysicsSpec::ViscousStress::full, "full"}}};
inline constexpr NameTable<RegionSpec::Lattice, 4> lattice_names{{{RegionSpec::Lattice::cubic, "cubic"},
                                                                  {RegionSpec::Lattice::hexagonal, "hexagonal"},
                                                                  {RegionSpec::Lattice::face_centred, "face-centred"},
                                                                  {RegionSpec::Lattice::relaxed, "relaxed"}}};
inline constexpr NameTable<ShapeSpec::Type, 3> shape_names{{{ShapeSpec::Type::box, "box"},
                                                            {ShapeSpec::Type::sphere, "sphere"},
                                                            {ShapeSpec::Type::layer, "layer"}}};
inline constexpr NameTable<SideSpec::Type, 3> side_names{{{SideSpec::Type::periodic, "periodic"},
                                                          {SideSpec::Type::wall, "wall"},
                                                          {SideSpec::Type::free_surface, "free-surface"}}};
inline constexpr NameTable<SideSpec::Velocity, 2> wall_velocity_names{{{SideSpec::Velocity::no_slip, "no-slip"},
                                                                       {SideSpec::Velocity::free_slip, "free-slip"}}};
inline constexpr NameTable<SideSpec::Thermal, 2> thermal_names{{{SideSpec::Thermal::adiabatic, "adiabatic"},
                                                                {SideSpec::Thermal::isothermal, "isothermal"}}};

// The schema has already checked the spelling, so a miss is a mismatch between schema and code.
template <class E, std::size_t N>
E from_name(const NameTable<E, N>& table, std::string_view name) {
    for (const auto& [value, spelling] : table)
        if (spelling == name) return value;
    throw std::logic_error("scenario: no enumerator spelled '" + std::string(name) + "'");
}

template <class E, std::size_t N>
std::string name_of(const NameTable<E, N>& table, E value) {
    for (const auto& [v, spelling] : table)
        if (v == value) return std::string(spelling);
    throw std::logic_error("scenario: enumerator without a spelling");
}

inline constexpr std::array<const char*, 3> axis_keys{"x", "y", "z"};

}  // namespace disph::detail
