// The typed Scenario from a schema-valid spec; absent keys keep the defaults of the C++ structs.
#include "disph/scenario/presets.hpp"
#include "names.hpp"
#include "steps.hpp"

#include <algorithm>

namespace disph::detail {

namespace {

using nlohmann::json;

// Overwrites out with j[key] when present: the default is whatever the struct was initialised with.
template <class T>
void read(const json& j, const char* key, T& out) {
    if (const auto it = j.find(key); it != j.end()) out = it->get<T>();
}

template <class E, std::size_t N>
void read_enum(const json& j, const char* key, const NameTable<E, N>& names, E& out) {
    if (const auto it = j.find(key); it != j.end()) out = from_name(names, it->get<std::string>());
}

void require_length(const json& array, int dim, const std::string& pointer) {
    if (static_cast<int>(array.size()) != dim)
        throw SpecError(pointer, "expected " + std::to_string(dim) + " components (the dimension), found " +
                                     std::to_string(array.size()));
}

std::array<double, 3> read_vector(const json& array, int dim, const std::string& pointer) {
    require_length(array, dim, pointer);
    std::array<double, 3> v{};
    for (int k = 0; k < dim; ++k) v[static_cast<std::size_t>(k)] = array[static_cast<std::size_t>(k)].get<double>();
    return v;
}

FieldSpec read_field(const json& j) {
    FieldSpec f;
    if (j.is_string()) f.expression = j.get<std::string>();
    else f.value = j.get<double>();
    return f;
}

MaterialSpec read_material(const json& j) {
    MaterialSpec m;
    m.name = j.at("name").get<std::string>();
    m.eos = j.at("eos");
    if (j.contains("c_V")) m.c_V = j.at("c_V").get<double>();
    read(j, "viscosity", m.viscosity);
    read(j, "conductivity", m.conductivity);
    return m;
}

ShapeSpec read_shape(const json& j, int dim, const std::string& pointer) {
    ShapeSpec s;
    s.type = from_name(shape_names, j.at("type").get<std::string>());
    switch (s.type) {
        case ShapeSpec::Type::box:
            s.min = read_vector(j.at("min"), dim, at(pointer, "min"));
            s.max = read_vector(j.at("max"), dim, at(pointer, "max"));
            break;
        case ShapeSpec::Type::sphere:
            s.center = read_vector(j.at("center"), dim, at(pointer, "center"));
            s.radius = j.at("radius").get<double>();
            break;
        case ShapeSpec::Type::layer:
            s.bottom = read_field(j.at("bottom"));
            s.top = read_field(j.at("top"));
            break;
    }
    return s;
}

RegionSpec read_region(const json& j, int dim, double top, const std::string& pointer) {
    RegionSpec r;
    r.material = j.at("material").get<std::string>();
    r.shape = read_shape(j.at("shape"), dim, at(pointer, "shape"));
    r.spacing_in_spec = j.at("spacing").get<double>();
    read_enum(j, "lattice", lattice_names, r.lattice);
    if (const json& P = j.at("pressure"); P.is_object()) {
        const json& h = P.at("hydrostatic");
        r.hydrostatic = ColumnReference{h.at("pressure").get<double>(), h.value("height", top)};
    } else {
        r.pressure = read_field(P);
    }
    if (const json& T = j.at("temperature"); T.is_object()) r.adiabatic = T.at("adiabatic").at("temperature").get<double>();
    else r.temperature = read_field(T);
    if (const auto it = j.find("velocity"); it != j.end()) {
        require_length(*it, dim, at(pointer, "velocity"));
        for (int k = 0; k < dim; ++k)
            r.velocity[static_cast<std::size_t>(k)] = read_field((*it)[static_cast<std::size_t>(k)]);
    }
    return r;
}

// A string is the file alone; the object form adds the material mapping and the wall spacing.
InitialConditionsSpec read_initial_conditions(const json& j) {
    InitialConditionsSpec ic;
    if (j.is_string()) {
        ic.file = j.get<std::string>();
        return ic;
    }
    ic.file = j.at("file").get<std::string>();
    if (const auto it = j.find("material_ids"); it != j.end())
        for (const auto& [id, name] : it->items()) ic.material_ids[std::stoll(id)] = name.get<std::string>();
    if (j.contains("material")) ic.material = j.at("material").get<std::string>();
    if (j.contains("wall_spacing")) ic.wall_spacing = j.at("wall_spacing").get<double>();
    read_enum(j, "smoothing_length", ic_smoothing_length_names, ic.smoothing_length);
    return ic;
}

SideSpec read_side(const json& j, int dim, const std::string& pointer) {
    SideSpec s;
    s.type = from_name(side_names, j.at("type").get<std::string>());
    if (s.type != SideSpec::Type::wall) return s;
    read_enum(j, "velocity", wall_velocity_names, s.velocity);
    read_enum(j, "thermal", thermal_names, s.thermal);
    read(j, "temperature", s.temperature);
    if (j.contains("wall_velocity")) s.wall_velocity = read_vector(j.at("wall_velocity"), dim, at(pointer, "wall_velocity"));
    read(j, "layers", s.layers);
    return s;
}

AxisBoundary read_axis(const json& j, int dim, const std::string& pointer) {
    AxisBoundary a;
    if (j.is_string()) return a;  // "periodic": both sides periodic, the SideSpec default
    a.lower = read_side(j.at("lower"), dim, at(pointer, "lower"));
    a.upper = read_side(j.at("upper"), dim, at(pointer, "upper"));
    return a;
}

std::array<AxisBoundary, 3> read_boundaries(const json& j, int dim) {
    if (dim == 2 && j.contains("z")) throw SpecError("/boundaries/z", "a 2-D scene has no z axis");
    std::array<AxisBoundary, 3> b{};
    for (int k = 0; k < dim; ++k) {
        const std::string pointer = at("/boundaries", axis_keys[static_cast<std::size_t>(k)]);
        const auto it = j.find(axis_keys[static_cast<std::size_t>(k)]);
        if (it == j.end()) throw SpecError(pointer, "missing boundary for this axis");
        b[static_cast<std::size_t>(k)] = read_axis(*it, dim, pointer);
    }
    return b;
}

PhysicsSpec read_physics(const json& j, int dim) {
    PhysicsSpec p;
    if (j.contains("gravity")) p.gravity = read_vector(j.at("gravity"), dim, "/physics/gravity");
    if (const auto it = j.find("artificial_viscosity"); it != j.end()) {
        read(*it, "enabled", p.artificial_viscosity);
        read(*it, "alpha", p.av_alpha);
        read(*it, "beta", p.av_beta);
        read(*it, "balsara", p.balsara);
    }
    read(j, "viscosity", p.viscosity);
    read_enum(j, "viscous_stress", viscous_stress_names, p.viscous_stress);
    read(j, "conduction", p.conduction);
    read(j, "isothermal", p.isothermal);
    return p;
}

// A preset fills in its keys first; keys the spec gives are read after it and win.
void apply_preset(const json& j, NumericsSpec& n) {
    const auto it = j.find("preset");
    if (it == j.end()) return;
    n.preset = it->get<std::string>();
    const Preset* p = find_preset(n.preset);
    if (!p) throw std::logic_error("scenario: no preset spelled '" + n.preset + "'");  // the schema lists them
    n.resolution_factor = p->resolution_factor;
    n.kernel = p->kernel;
    n.h_factor = p->h_factor;
    n.cfl = p->cfl;
}

NumericsSpec read_numerics(const json& j) {
    NumericsSpec n;
    apply_preset(j, n);
    read(j, "resolution_factor", n.resolution_factor);
    read_enum(j, "scheme", scheme_names, n.scheme);
    read(j, "wall_correction", n.wall_correction);
    read_enum(j, "kernel", kernel_names, n.kernel);
    read(j, "h_factor", n.h_factor);
    read_enum(j, "smoothing_length", smoothing_length_names, n.smoothing_length);
    read(j, "cfl", n.cfl);
    read(j, "force_factor", n.force_factor);
    read(j, "viscous_factor", n.viscous_factor);
    read(j, "conduction_factor", n.conduction_factor);
    read(j, "inertia_factor", n.inertia_factor);
    read(j, "laplacian_normalisation", n.laplacian_normalisation);
    read(j, "gradient_correction", n.gradient_correction);
    read(j, "shifting", n.shifting);
    read(j, "shifting_factor", n.shifting_factor);
    read(j, "wall_clearance", n.wall_clearance);
    read(j, "density_diffusion", n.density_diffusion);
    read_enum(j, "pressure_force", pressure_force_names, n.pressure_force);
    if (const auto it = j.find("iteration"); it != j.end()) {
        read(*it, "tolerance", n.iteration_tolerance);
        read(*it, "max_iterations", n.iteration_max);
    }
    read(j, "pressure_floor", n.pressure_floor);
    read(j, "neighbor_skin", n.neighbor_skin);
    return n;
}

OutputSpec read_output(const json& j) {
    OutputSpec o;
    read(j, "times", o.times);
    read(j, "interval", o.interval);
    read(j, "diagnostics_every", o.diagnostics_every);
    read(j, "compression", o.compression);
    return o;
}

StopSpec read_stop(const json& j) {
    StopSpec s;
    read(j, "time", s.time);
    read(j, "steps", s.steps);
    return s;
}

const json& section(const json& spec, const char* key) {
    static const json empty = json::object();
    const auto it = spec.find(key);
    return it == spec.end() ? empty : *it;
}

// Numerics defaults that depend on the rest of the spec (docs/physics.md, "Default numerics"): the gradient
// correction wherever it is valid (③ with fixed h); for liquids (no material a gas) particle shifting, and the
// density diffusion wherever there is a continuity equation (③, ④).
void read_adaptive_defaults(const json& j, Scenario& s) {
    NumericsSpec& n = s.numerics;
    if (!j.contains("gradient_correction"))
        n.gradient_correction = n.scheme == Scheme::disph_smoothed && n.smoothing_length == NumericsSpec::SmoothingLength::fixed;
    const bool liquid = std::none_of(s.materials.begin(), s.materials.end(),
                                     [](const MaterialSpec& m) { return m.eos.value("type", "") == "ideal-gas"; });
    if (!j.contains("shifting")) n.shifting = liquid;
    if (!j.contains("density_diffusion"))
        n.density_diffusion =
            liquid && has_continuity_equation(n.scheme) ? density_diffusion_default : 0.0;
}

}  // namespace

Scenario read_scenario(const json& spec) {
    Scenario s;
    s.name = spec.at("name").get<std::string>();
    read(spec, "description", s.description);
    s.dimension = spec.at("dimension").get<int>();
    const int dim = s.dimension;
    s.domain_min = read_vector(spec.at("domain").at("min"), dim, "/domain/min");
    s.domain_max = read_vector(spec.at("domain").at("max"), dim, "/domain/max");

    const json& materials = spec.at("materials");
    for (const auto& m : materials) s.materials.push_back(read_material(m));
    if (const auto it = spec.find("regions"); it != spec.end()) {
        for (std::size_t i = 0; i < it->size(); ++i) s.regions.push_back(read_region((*it)[i], dim, s.domain_max[static_cast<std::size_t>(dim - 1)], at("/regions", i)));
    }
    if (spec.contains("initial_conditions")) s.initial_conditions = read_initial_conditions(spec.at("initial_conditions"));

    s.boundaries = read_boundaries(spec.at("boundaries"), dim);
    s.physics = read_physics(section(spec, "physics"), dim);
    s.numerics = read_numerics(section(spec, "numerics"));
    read_adaptive_defaults(section(spec, "numerics"), s);
    for (auto& r : s.regions) r.spacing = r.spacing_in_spec * s.numerics.resolution_factor;
    s.output = read_output(section(spec, "output"));
    s.stop = read_stop(spec.at("stop"));
    return s;
}

}  // namespace disph::detail
