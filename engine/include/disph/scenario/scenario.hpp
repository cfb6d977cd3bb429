// Typed scenario: the parsed, validated and defaulted form of a JSON scenario spec.
#pragma once

#include "disph/kernels/kernel.hpp"
#include "disph/scenario/json_schema.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace disph {

// A spec error names the JSON pointer of the offending value. Schema validation reports every violation at
// once: what() is the first on one line with the pointers of the others, entries() holds them all.
class SpecError : public std::runtime_error {
  public:
    using Entry = JsonSchema::Violation;  // a pointer and a message
    SpecError(std::string pointer, const std::string& message) : SpecError(std::vector<Entry>{{std::move(pointer), message}}) {}
    explicit SpecError(std::vector<Entry> entries);  // at least one (std::logic_error otherwise)
    const std::string& pointer() const { return entries_.front().pointer; }  // of the first
    const std::vector<Entry>& entries() const { return entries_; }

  private:
    std::vector<Entry> entries_;
};

// "pointer: message" of the first entry, then "(and N more: pointer, ...)": SpecError::what(), and the detail
// of the service's problem and of a bad server configuration.
std::string one_line_summary(const std::vector<SpecError::Entry>& entries);

inline constexpr double density_diffusion_default = 0.1;  // δ of the δ-SPH papers (Marrone et al. 2011)

enum class Scheme { ssph, disph_iterative, disph_smoothed, disph_raw };

// ③ and ④ integrate ρ (a continuity equation); SSPH and ① compute it from the positions.
constexpr bool has_continuity_equation(Scheme s) { return s == Scheme::disph_smoothed || s == Scheme::disph_raw; }

// A scalar initial field: a constant or a muparser expression of x, y, z (and named constants).
struct FieldSpec {
    double value = 0.0;
    std::string expression;  // empty: use value
    bool is_expression() const { return !expression.empty(); }
};

struct MaterialSpec {
    std::string name;
    nlohmann::json eos;             // {"type": ..., parameters}; built by eos::make_eos
    std::optional<double> c_V;      // overrides the EOS c_V in the temperature equation [J/(kg K)]
    double viscosity = 0.0;         // dynamic viscosity η [Pa s]
    double conductivity = 0.0;      // thermal conductivity k [W/(m K)]
};

struct ShapeSpec {
    enum class Type { box, sphere, layer } type = Type::box;
    std::array<double, 3> min{}, max{};   // box (layer: sideways extent is the domain)
    std::array<double, 3> center{};       // sphere (disk in 2-D)
    double radius = 0.0;
    FieldSpec bottom, top;                // layer: interface heights along the last axis, may be expressions
};

// The pressure at one height of a vertical column (along the last axis); below and above it follows
// from dp/dz = ρ(p, T) g_z (hydrostatic.hpp).
struct ColumnReference {
    double pressure = 0.0;          // [Pa]
    double height = 0.0;            // [m]; the domain top when the spec leaves it out
};

struct RegionSpec {
    std::string material;
    int material_index = 0;
    ShapeSpec shape;
    double spacing = 0.0;                  // lattice spacing Δx [m]: the spec's value times /numerics/resolution_factor
    double spacing_in_spec = 0.0;          // /regions/i/spacing as written [m] (the normal form keeps it)
    enum class Lattice { cubic, hexagonal, face_centred, relaxed } lattice = Lattice::hexagonal;
    FieldSpec pressure, temperature;       // initial P [Pa], T [K]; density follows from the EOS
    std::optional<ColumnReference> hydrostatic;  // P from dp/dz = ρ(p, T) g_z through the column (replaces pressure)
    std::optional<double> adiabatic;       // T [K] at the hydrostatic reference height, T elsewhere on the adiabat
                                           // dT/dp = γ_th T/K_S through the column (replaces temperature)
    std::array<FieldSpec, 3> velocity{};   // initial v [m/s]
};

struct SideSpec {
    enum class Type { periodic, wall, free_surface } type = Type::periodic;
    enum class Velocity { no_slip, free_slip } velocity = Velocity::no_slip;
    enum class Thermal { adiabatic, isothermal } thermal = Thermal::adiabatic;
    double temperature = 0.0;              // isothermal wall temperature [K]
    std::array<double, 3> wall_velocity{}; // tangential wall velocity [m/s]
    int layers = 0;                        // wall layers; 0 = enough to fill the kernel support
};

struct AxisBoundary {
    SideSpec lower, upper;
};

struct PhysicsSpec {
    std::array<double, 3> gravity{};       // uniform body force per unit mass [m/s^2]
    bool artificial_viscosity = true;
    double av_alpha = 1.0, av_beta = 2.0;
    bool balsara = true;
    bool viscosity = false;                // physical viscosity
    // laplacian: Morris ∇·(η∇v); full: ∇·[η(∇v + ∇vᵀ)] plus the bulk term (docs/physics.md)
    enum class ViscousStress { laplacian, full } viscous_stress = ViscousStress::laplacian;
    bool conduction = false;               // Cleary–Monaghan heat conduction
    bool isothermal = false;               // hold every particle's temperature fixed (dT/dt = 0)
};

struct NumericsSpec {
    std::string preset;                    // /numerics/preset (presets.hpp); empty: none
    double resolution_factor = 1.0;        // multiplies every region's spacing
    Scheme scheme = Scheme::disph_smoothed;
    bool wall_correction = true;           // Shepard-corrected markers (docs/method.md §3); false: plain kernel sums
    kernels::KernelType kernel = kernels::KernelType::wendland_c2;
    double h_factor = 1.3;                 // h = h_factor * Δx
    enum class SmoothingLength { adaptive, fixed } smoothing_length = SmoothingLength::fixed;
    double cfl = 0.25;
    double force_factor = 0.25;
    double viscous_factor = 0.125;         // Δt ≤ C ρ h²/η (docs/numerics-notes.md §1.4)
    double conduction_factor = 0.125;      // Δt ≤ C ρ c_V h²/k
    double inertia_factor = 1.0;           // variable-inertia factor ξ ≥ 1 on the momentum equation (docs/physics.md)
    bool laplacian_normalisation = true;   // divide the viscosity/conduction pair sums by the kernel's second moment
    // Absent from the spec, these two follow it (read.cpp): the correction for ③ with fixed h, shifting for liquids.
    bool gradient_correction = false;      // ③: kernel-gradient correction C_i = M_i⁻¹ in force and continuity
    bool shifting = false;                 // particle shifting (hydro/shifting_kern.hpp)
    double shifting_factor = 1.0;          // C_δ of the shifting displacement
    double wall_clearance = 0.1;           // fluid particles stay this many wall spacings inside a wall face
    // Absent from the spec: density_diffusion_default for liquids with ③ and ④, else 0 (read.cpp).
    double density_diffusion = 0.0;        // δ of the δ-SPH density diffusion (hydro/density_diffusion_kern.hpp)
    // The pressure in the force: absolute P, or P − p_ref with p_ref the lowest initial fluid pressure; automatic
    // chooses relative for ③ and SSPH with shifting in a domain the fluid fills and closes on every side
    // (docs/physics.md).
    enum class PressureForce { automatic, absolute, relative } pressure_force = PressureForce::automatic;
    double iteration_tolerance = 1e-6;     // disph-iterative: relative change of p between iterations
    int iteration_max = 200;               // the map contracts by only ≈ 1 − P/K_T per iteration (docs/physics.md)
    double pressure_floor = 0.0;           // DISPH needs p > 0: pressures are clamped to at least this [Pa]
    double neighbor_skin = 0.1;            // largest Verlet skin, a fraction of the support radius (sim/verlet_skin.hpp)
};

struct OutputSpec {
    std::vector<double> times;             // snapshot times [s]
    double interval = 0.0;                 // or every interval [s] (0 = only the listed times and the end)
    int diagnostics_every = 1;             // steps between diagnostics rows
    int compression = 4;                   // deflate level 0–9
};

struct StopSpec {
    double time = 0.0;                     // simulation time [s]
    std::uint64_t steps = 0;               // 0 = no step limit
};

// Particles read from an HDF5 file instead of regions (docs/initial-conditions.md): a disph snapshot, or SWIFT/GADGET
// initial conditions, whose missing density, temperature and materials follow from the spec.
struct InitialConditionsSpec {
    std::string file;                      // a path; the job service accepts only "upload:sha256:<hex>" (docs/api.md)
    // File MaterialIDs -> spec materials, given explicitly (/initial_conditions/material_ids); ids absent here go
    // through the SWIFT table of io/swift_materials.hpp. Indices are resolved by check_semantics.
    std::map<std::int64_t, std::string> material_ids;
    std::map<std::int64_t, int> material_index;
    std::optional<std::string> material;   // every particle's material when the file has no MaterialIDs
    std::optional<int> material_index_of_all;  // its index (check_semantics)
    std::optional<double> wall_spacing;    // spacing of the wall lattice around the particles [m]
    // What the file's SmoothingLength h means: disph's (support 2h), SWIFT's (support kernel_gamma h, the gamma of
    // SWIFT's kernel_hydro.h for /numerics/kernel) or GADGET-2's (support h). Ignored for a disph snapshot.
    enum class SmoothingLength { disph, swift, gadget } smoothing_length = SmoothingLength::swift;
};

struct Scenario {
    std::string name;
    std::string description;               // free text, may be empty
    int dimension = 2;
    std::array<double, 3> domain_min{}, domain_max{};
    std::vector<MaterialSpec> materials;
    std::vector<RegionSpec> regions;
    std::optional<InitialConditionsSpec> initial_conditions;  // replaces regions
    std::array<AxisBoundary, 3> boundaries{};
    PhysicsSpec physics;
    NumericsSpec numerics;
    OutputSpec output;
    StopSpec stop;
    nlohmann::json normalised;             // the spec with every default filled in (written to run.json)
};

// Validates the spec against schemas/scenario.schema.json, applies defaults, and returns the typed form.
// Throws SpecError with the JSON pointer of the first offending value.
Scenario parse_scenario(const nlohmann::json& spec);

// Applies "--set /json/pointer=value": value is read as JSON if it parses, else as a string.
void apply_override(nlohmann::json& spec, const std::string& assignment);

// Names reach HDF5 attributes, file headers and logs: no control characters (NUL, newline, DEL, ...).
bool is_printable_name(std::string_view name);

// The scenario JSON schema (draft-07) embedded in the library.
const nlohmann::json& scenario_schema();

std::string to_string(Scheme s);

}  // namespace disph
