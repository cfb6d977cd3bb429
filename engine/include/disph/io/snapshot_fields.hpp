// The particle datasets of a snapshot: HDF5 name, SI unit as cgs exponents, description, and the Particles field.
#pragma once

#include "disph/core/particles.hpp"

#include <array>
#include <cstdint>
#include <string_view>
#include <type_traits>
#include <utility>

namespace disph::io {

// Powers of mass, length, time, current and temperature (SWIFT's "U_M exponent" … "U_T exponent").
struct UnitExponents {
    float M = 0, L = 0, t = 0, I = 0, T = 0;
};

// SI base units in cgs, as written to /Units (SWIFT's "Unit mass in cgs (U_M)" etc.).
inline constexpr double unit_mass_in_cgs = 1000.0;       // kg -> g
inline constexpr double unit_length_in_cgs = 100.0;      // m -> cm
inline constexpr double unit_time_in_cgs = 1.0;          // s
inline constexpr double unit_current_in_cgs = 1.0;       // A
inline constexpr double unit_temperature_in_cgs = 1.0;   // K

// Names of the /Units attributes and of the per-dataset exponent attributes, in the order M, L, t, I, T.
inline constexpr std::array<std::string_view, 5> unit_attribute_names = {
    "Unit mass in cgs (U_M)", "Unit length in cgs (U_L)", "Unit time in cgs (U_t)", "Unit current in cgs (U_I)",
    "Unit temperature in cgs (U_T)"};
inline constexpr std::array<double, 5> unit_values_in_cgs = {unit_mass_in_cgs, unit_length_in_cgs, unit_time_in_cgs,
                                                             unit_current_in_cgs, unit_temperature_in_cgs};
inline constexpr std::array<std::string_view, 5> exponent_attribute_names = {
    "U_M exponent", "U_L exponent", "U_t exponent", "U_I exponent", "U_T exponent"};
inline constexpr std::string_view conversion_attribute_name = "Conversion factor to CGS (not including cosmology)";

// The /Code Code of files written here; other codes' files are read as initial conditions. Snapshots written
// before /Header Code became "SWIFT" carry code_name there instead, and are read as disph files too.
inline constexpr std::string_view code_name = "disph";
// The /Header Code of files written here: the layout is SWIFT's, and yt picks its SWIFT frontend by this value.
inline constexpr std::string_view header_code_name = "SWIFT";

// Factor that turns a value in SI units into cgs: 1000^M * 100^L.
double cgs_conversion_factor(const UnitExponents& u);

struct FieldInfo {
    std::string_view name;         // dataset name under /PartType0 and /PartType2 (singular GADGET names)
    std::string_view description;  // the "Description" attribute, with the SI unit
    UnitExponents units;
    bool required_in_ic = false;   // must be present in an initial-conditions file not written by disph
};

namespace fields {
inline constexpr FieldInfo coordinates{"Coordinates", "Position [m]; z = 0 in 2-D", {0, 1, 0, 0, 0}, true};
inline constexpr FieldInfo velocities{"Velocities", "Velocity [m/s]", {0, 1, -1, 0, 0}, true};
inline constexpr FieldInfo masses{"Masses", "Mass [kg]", {1, 0, 0, 0, 0}, true};
inline constexpr FieldInfo smoothing_length{"SmoothingLength", "Smoothing length h [m]; the kernel support is 2h",
                                            {0, 1, 0, 0, 0}, true};
inline constexpr FieldInfo density{"Density", "Density [kg/m^3]", {1, -3, 0, 0, 0}};
inline constexpr FieldInfo internal_energy{"InternalEnergy", "Specific internal energy u [J/kg]", {0, 2, -2, 0, 0}};
inline constexpr FieldInfo pressure{"Pressure", "Thermodynamic (EOS) pressure P [Pa]", {1, -1, -2, 0, 0}};
inline constexpr FieldInfo temperature{"Temperature", "Temperature [K]", {0, 0, 0, 0, 1}};
inline constexpr FieldInfo material_ids{"MaterialIDs",
                                        "Material index into /Header MaterialNames, -1 = none (walls) [-]", {}};
inline constexpr FieldInfo particle_ids{"ParticleIDs", "Persistent particle id [-]", {}, true};
inline constexpr FieldInfo y{"Y", "DISPH pressure-volume Y = p dV [J]", {1, 2, -2, 0, 0}};
inline constexpr FieldInfo smoothed_pressure{"SmoothedPressure", "Smoothed pressure pbar = sum_j Y_j W_ij [Pa]",
                                             {1, -1, -2, 0, 0}};
// Under SSPH the smoothed quantity y_i is the density.
inline constexpr FieldInfo smoothed_density{"SmoothedPressure", "Smoothed quantity y_i = rho_i (SSPH) [kg/m^3]",
                                            {1, -3, 0, 0, 0}};
inline constexpr FieldInfo accelerations{"Accelerations", "Acceleration [m/s^2]", {0, 1, -2, 0, 0}};
inline constexpr FieldInfo temperature_rate{"TemperatureRate", "Temperature rate dT/dt [K/s]", {0, 0, -1, 0, 1}};
inline constexpr FieldInfo density_rate{"DensityRate", "Density rate drho/dt (DISPH continuity) [kg/(m^3 s)]",
                                        {1, -3, -1, 0, 0}};
inline constexpr FieldInfo sound_speed{"SoundSpeed", "Sound speed c_s [m/s]", {0, 1, -1, 0, 0}};
inline constexpr FieldInfo signal_velocity{"SignalVelocity", "Maximum pair signal velocity v_sig [m/s]",
                                           {0, 1, -1, 0, 0}};
inline constexpr FieldInfo gruneisen{"GruneisenParameter", "Gruneisen parameter gamma_th [-]", {}};
inline constexpr FieldInfo specific_heat{"SpecificHeatCV", "Specific heat at constant volume c_V [J/(kg K)]",
                                         {0, 2, -2, 0, -1}};
inline constexpr FieldInfo velocity_divergence{"VelocityDivergence", "Velocity divergence div v [1/s]",
                                               {0, 0, -1, 0, 0}};
inline constexpr FieldInfo velocity_curl{"VelocityCurl", "Velocity curl magnitude |curl v| [1/s]", {0, 0, -1, 0, 0}};
inline constexpr FieldInfo balsara{"BalsaraSwitch", "Balsara shear-switch factor [-]", {}};
}  // namespace fields

// Calls f(info, member) for every stored field of p, in file order. member is p's std::vector of Vec<Dim>
// (stored as [N,3] f64), double ([N] f64), std::int32_t ([N] i32) or std::uint64_t ([N] u64).
// P is Particles<Dim> or const Particles<Dim>; pbar_is_density selects the SSPH unit of SmoothedPressure.
template <class P, class F>
void for_each_field(P& p, bool pbar_is_density, F&& f) {
    f(fields::coordinates, p.x);
    f(fields::velocities, p.v);
    f(fields::masses, p.m);
    f(fields::smoothing_length, p.h);
    f(fields::density, p.rho);
    f(fields::internal_energy, p.u);
    f(fields::pressure, p.P);
    f(fields::temperature, p.T);
    f(fields::material_ids, p.material);
    f(fields::particle_ids, p.id);
    f(fields::y, p.Y);
    f(pbar_is_density ? fields::smoothed_density : fields::smoothed_pressure, p.pbar);
    f(fields::accelerations, p.a);
    f(fields::temperature_rate, p.dTdt);
    f(fields::density_rate, p.drhodt);
    f(fields::sound_speed, p.cs);
    f(fields::signal_velocity, p.vsig);
    f(fields::gruneisen, p.gamma_th);
    f(fields::specific_heat, p.c_V);
    f(fields::velocity_divergence, p.divv);
    f(fields::velocity_curl, p.curlv);
    f(fields::balsara, p.balsara);
}

// The bytes of one particle's datasets before compression (Vec<Dim> fields are stored as 3 columns in 2-D too).
template <int Dim>
std::size_t snapshot_bytes_per_particle() {
    const Particles<Dim> none;
    std::size_t bytes = 0;
    for_each_field(none, false, [&](const FieldInfo&, const auto& member) {
        using T = typename std::decay_t<decltype(member)>::value_type;
        bytes += std::is_same_v<T, Vec<Dim>> ? 3 * sizeof(double) : sizeof(T);
    });
    return bytes;
}

// Particle group names: fluid particles are GADGET type 0, wall particles type 2.
inline constexpr std::string_view fluid_group = "PartType0";
inline constexpr std::string_view wall_group = "PartType2";
inline constexpr int wall_type = 2;

}  // namespace disph::io
