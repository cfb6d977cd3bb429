// The normal form of a scenario: every key present, defaults filled in, shorthands expanded.
#include "names.hpp"
#include "steps.hpp"

namespace disph::detail {

namespace {

using nlohmann::json;

json vector(const std::array<double, 3>& v, int dim) {
    json a = json::array();
    for (int k = 0; k < dim; ++k) a.push_back(v[static_cast<std::size_t>(k)]);
    return a;
}

json field(const FieldSpec& f) { return f.is_expression() ? json(f.expression) : json(f.value); }

json material(const MaterialSpec& m) {
    json j = {{"name", m.name}, {"eos", m.eos}, {"viscosity", m.viscosity}, {"conductivity", m.conductivity}};
    if (m.c_V) j["c_V"] = *m.c_V;
    return j;
}

json shape(const ShapeSpec& s, int dim) {
    json j = {{"type", name_of(shape_names, s.type)}};
    switch (s.type) {
        case ShapeSpec::Type::box: j["min"] = vector(s.min, dim); j["max"] = vector(s.max, dim); break;
        case ShapeSpec::Type::sphere: j["center"] = vector(s.center, dim); j["radius"] = s.radius; break;
        case ShapeSpec::Type::layer: j["bottom"] = field(s.bottom); j["top"] = field(s.top); break;
    }
    return j;
}

json region(const RegionSpec& r, int dim) {
    json velocity = json::array();
    for (int k = 0; k < dim; ++k) velocity.push_back(field(r.velocity[static_cast<std::size_t>(k)]));
    const json pressure = r.hydrostatic ? json{{"hydrostatic", {{"pressure", r.hydrostatic->pressure}, {"height", r.hydrostatic->height}}}}
                                        : field(r.pressure);
    const json temperature = r.adiabatic ? json{{"adiabatic", {{"temperature", *r.adiabatic}}}} : field(r.temperature);
    return {{"material", r.material}, {"shape", shape(r.shape, dim)}, {"spacing", r.spacing_in_spec},
            {"lattice", name_of(lattice_names, r.lattice)}, {"pressure", pressure},
            {"temperature", temperature}, {"velocity", velocity}};
}

json side(const SideSpec& s, int dim) {
    json j = {{"type", name_of(side_names, s.type)}};
    if (s.type != SideSpec::Type::wall) return j;
    j["velocity"] = name_of(wall_velocity_names, s.velocity);
    j["thermal"] = name_of(thermal_names, s.thermal);
    if (s.thermal == SideSpec::Thermal::isothermal) j["temperature"] = s.temperature;
    j["wall_velocity"] = vector(s.wall_velocity, dim);
    j["layers"] = s.layers;
    return j;
}

json physics(const PhysicsSpec& p, int dim) {
    return {{"gravity", vector(p.gravity, dim)},
            {"artificial_viscosity",
             {{"enabled", p.artificial_viscosity}, {"alpha", p.av_alpha}, {"beta", p.av_beta}, {"balsara", p.balsara}}},
            {"viscosity", p.viscosity},
            {"viscous_stress", name_of(viscous_stress_names, p.viscous_stress)},
            {"conduction", p.conduction},
            {"isothermal", p.isothermal}};
}

json numerics(const NumericsSpec& n) {
    json j = {{"resolution_factor", n.resolution_factor},
              {"scheme", name_of(scheme_names, n.scheme)},
              {"wall_correction", n.wall_correction},
              {"kernel", name_of(kernel_names, n.kernel)},
              {"h_factor", n.h_factor},
              {"smoothing_length", name_of(smoothing_length_names, n.smoothing_length)},
              {"cfl", n.cfl},
              {"force_factor", n.force_factor},
              {"viscous_factor", n.viscous_factor},
              {"conduction_factor", n.conduction_factor},
              {"inertia_factor", n.inertia_factor},
              {"laplacian_normalisation", n.laplacian_normalisation},
              {"gradient_correction", n.gradient_correction},
              {"shifting", n.shifting},
              {"shifting_factor", n.shifting_factor},
              {"wall_clearance", n.wall_clearance},
              {"density_diffusion", n.density_diffusion},
              {"pressure_force", name_of(pressure_force_names, n.pressure_force)},
              {"iteration", {{"tolerance", n.iteration_tolerance}, {"max_iterations", n.iteration_max}}},
              {"pressure_floor", n.pressure_floor},
              {"neighbor_skin", n.neighbor_skin}};
    if (!n.preset.empty()) j["preset"] = n.preset;
    return j;
}

json initial_conditions(const InitialConditionsSpec& ic) {
    json j = {{"file", ic.file}, {"smoothing_length", name_of(ic_smoothing_length_names, ic.smoothing_length)}};
    if (!ic.material_ids.empty()) {
        j["material_ids"] = json::object();
        for (const auto& [id, name] : ic.material_ids) j["material_ids"][std::to_string(id)] = name;
    }
    if (ic.material) j["material"] = *ic.material;
    if (ic.wall_spacing) j["wall_spacing"] = *ic.wall_spacing;
    return j;
}

}  // namespace

json normalise(const Scenario& s) {
    const int dim = s.dimension;
    json j = {{"name", s.name}, {"dimension", dim}};
    if (!s.description.empty()) j["description"] = s.description;
    j["domain"] = {{"min", vector(s.domain_min, dim)}, {"max", vector(s.domain_max, dim)}};
    j["materials"] = json::array();
    for (const auto& m : s.materials) j["materials"].push_back(material(m));
    if (s.initial_conditions) {
        j["initial_conditions"] = initial_conditions(*s.initial_conditions);
    } else {
        j["regions"] = json::array();
        for (const auto& r : s.regions) j["regions"].push_back(region(r, dim));
    }
    j["boundaries"] = json::object();
    for (int k = 0; k < dim; ++k) {
        const auto& b = s.boundaries[static_cast<std::size_t>(k)];
        j["boundaries"][axis_keys[static_cast<std::size_t>(k)]] = {{"lower", side(b.lower, dim)}, {"upper", side(b.upper, dim)}};
    }
    j["physics"] = physics(s.physics, dim);
    j["numerics"] = numerics(s.numerics);
    j["output"] = {{"times", s.output.times},
                   {"interval", s.output.interval},
                   {"diagnostics_every", s.output.diagnostics_every},
                   {"compression", s.output.compression}};
    j["stop"] = {{"time", s.stop.time}, {"steps", s.stop.steps}};
    return j;
}

}  // namespace disph::detail
