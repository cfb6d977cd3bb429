// Cross-field rules of the scenario spec that JSON Schema cannot express.
#include "names.hpp"
#include "steps.hpp"

#include "disph/eos/eos.hpp"
#include "disph/scenario/expression.hpp"
#include "disph/scenario/lattice.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

namespace disph::detail {

namespace {

std::string number(double v) {
    std::ostringstream os;
    os.precision(10);
    os << v;
    return os.str();
}

// Coordinates within this distance of a face count as on it.
double tolerance(const Scenario& s, int k) {
    return 1e-9 * (s.domain_max[static_cast<std::size_t>(k)] - s.domain_min[static_cast<std::size_t>(k)]);
}

void check_source(const Scenario& s) {
    if (!s.regions.empty() && s.initial_conditions)
        throw SpecError("/initial_conditions", "give either regions or initial_conditions, not both");
    if (s.regions.empty() && !s.initial_conditions)
        throw SpecError("/regions", "missing: give regions to fill with particles, or an initial_conditions file");
}

void check_names(const Scenario& s) {
    if (!is_printable_name(s.name)) throw SpecError("/name", "must not contain control characters");
    for (std::size_t i = 0; i < s.materials.size(); ++i)
        if (!is_printable_name(s.materials[i].name))
            throw SpecError(at(at("/materials", i), "name"), "must not contain control characters");
}

// Lattices, wall layers and cell lists count points along each axis in int: the domain may span at most
// 10^9 of the smallest spacing (and must have a finite length).
void check_domain(const Scenario& s) {
    constexpr double max_cells = 1e9;
    double dx = std::numeric_limits<double>::infinity();
    for (const auto& r : s.regions) dx = std::min(dx, r.spacing);
    for (int k = 0; k < s.dimension; ++k) {
        const auto K = static_cast<std::size_t>(k);
        if (!(s.domain_max[K] > s.domain_min[K]))
            throw SpecError(at("/domain/max", K), "must be greater than /domain/min/" + std::to_string(k));
        const double length = s.domain_max[K] - s.domain_min[K];
        if (!std::isfinite(length) || length / dx > max_cells)
            throw SpecError(at("/domain/max", K), "the domain is " + number(length) + " m long along axis " + axis_keys[K] +
                                                      ": at most " + number(max_cells) + " times the smallest spacing (" +
                                                      number(dx) + " m)");
    }
}

void check_materials(const Scenario& s) {
    std::set<std::string> names;
    for (std::size_t i = 0; i < s.materials.size(); ++i) {
        const auto& m = s.materials[i];
        const std::string pointer = at("/materials", i);
        if (!names.insert(m.name).second) throw SpecError(at(pointer, "name"), "duplicate material name '" + m.name + "'");
        try {
            eos::make_eos(m.eos);
        } catch (const std::exception& err) {
            throw SpecError(at(pointer, "eos"), err.what());
        }
    }
}

int material_index(const Scenario& s, const std::string& name, const std::string& pointer) {
    std::string known;
    for (std::size_t i = 0; i < s.materials.size(); ++i) {
        if (s.materials[i].name == name) return static_cast<int>(i);
        known += (known.empty() ? "" : ", ") + s.materials[i].name;
    }
    throw SpecError(pointer, "unknown material '" + name + "' (materials: " + known + ")");
}

void check_box(const Scenario& s, const ShapeSpec& box, const std::string& pointer) {
    for (int k = 0; k < s.dimension; ++k) {
        const auto K = static_cast<std::size_t>(k);
        const double tol = tolerance(s, k);
        if (!(box.max[K] > box.min[K]))
            throw SpecError(at(at(pointer, "max"), K), "must be greater than min/" + std::to_string(k));
        if (box.min[K] < s.domain_min[K] - tol)
            throw SpecError(at(at(pointer, "min"), K), "the box reaches outside the domain (/domain/min/" +
                                                           std::to_string(k) + " = " + number(s.domain_min[K]) + ")");
        if (box.max[K] > s.domain_max[K] + tol)
            throw SpecError(at(at(pointer, "max"), K), "the box reaches outside the domain (/domain/max/" +
                                                           std::to_string(k) + " = " + number(s.domain_max[K]) + ")");
    }
}

void check_shape(const Scenario& s, const ShapeSpec& shape, const std::string& pointer) {
    const int dim = s.dimension;
    switch (shape.type) {
        case ShapeSpec::Type::box: check_box(s, shape, pointer); break;
        case ShapeSpec::Type::sphere:
            for (int k = 0; k < dim; ++k) {
                const auto K = static_cast<std::size_t>(k);
                if (shape.center[K] < s.domain_min[K] || shape.center[K] > s.domain_max[K])
                    throw SpecError(at(at(pointer, "center"), K), "the centre lies outside the domain");
            }
            break;
        case ShapeSpec::Type::layer:
            if (shape.bottom.is_expression()) check_expression(shape.bottom.expression, at(pointer, "bottom"), dim, dim - 1);
            if (shape.top.is_expression()) check_expression(shape.top.expression, at(pointer, "top"), dim, dim - 1);
            if (!shape.bottom.is_expression() && !shape.top.is_expression() && !(shape.top.value > shape.bottom.value))
                throw SpecError(at(pointer, "top"), "must be greater than bottom");
            break;
    }
}

// A periodic axis that a region spans must hold a whole number of its lattice's periods; a hexagonal lattice
// stretches its rows and layers to fit, by at most max_hexagonal_stretch (lattice.hpp).
void check_tiling(const Scenario& s, const RegionSpec& r, const std::string& pointer) {
    for (int k = 0; k < s.dimension; ++k) {
        const auto K = static_cast<std::size_t>(k);
        if (!periodic_span(s, r.shape, k)) continue;
        const double L = s.domain_max[K] - s.domain_min[K];
        const double period = lattice_period(s.dimension, r.lattice, r.spacing, k);
        if (r.lattice == Lattice::hexagonal && k > 0) {
            const double stretch = tiling_stretch(L, period);
            if (std::abs(stretch - 1.0) > max_hexagonal_stretch)
                throw SpecError(at(pointer, "spacing"), std::string("axis ") + axis_keys[K] + " is periodic with length " +
                                                            number(L) + ": the hexagonal lattice's period " + number(period) +
                                                            " would have to be stretched by " + number(stretch) +
                                                            " to tile it (at most 1 ± " + number(max_hexagonal_stretch) + ")");
        } else if (!is_multiple(L, period)) {
            throw SpecError(at(pointer, "spacing"), std::string("axis ") + axis_keys[K] + " is periodic with length " +
                                                        number(L) + ", which is not a whole number of lattice periods (" +
                                                        number(period) + ")");
        }
    }
}

// Hydrostatic regions share one column (p_ref at z_ref, and T_ref when adiabatic) integrated along the
// last axis, so gravity must point along it and their references must agree.
void check_column(const Scenario& s) {
    const RegionSpec* first = nullptr;
    for (std::size_t i = 0; i < s.regions.size(); ++i) {
        const auto& r = s.regions[i];
        const std::string pointer = at("/regions", i);
        if (r.adiabatic && !r.hydrostatic)
            throw SpecError(at(at(pointer, "temperature"), "adiabatic"), "an adiabatic temperature needs a hydrostatic pressure");
        if (!r.hydrostatic) continue;
        if (!first) {
            first = &r;
            for (int k = 0; k + 1 < s.dimension; ++k)
                if (s.physics.gravity[static_cast<std::size_t>(k)] != 0.0)
                    throw SpecError(at("/physics/gravity", static_cast<std::size_t>(k)),
                                    "a hydrostatic region needs gravity along the last axis only");
            continue;
        }
        if (r.hydrostatic->pressure != first->hydrostatic->pressure || r.hydrostatic->height != first->hydrostatic->height)
            throw SpecError(at(at(pointer, "pressure"), "hydrostatic"),
                            "hydrostatic regions share one column: give every one the same pressure and height");
        if (r.adiabatic != first->adiabatic)
            throw SpecError(at(pointer, "temperature"),
                            "hydrostatic regions share one column: give all or none of them the same adiabatic temperature");
    }
}

void check_regions(Scenario& s) {
    const int dim = s.dimension;
    for (std::size_t i = 0; i < s.regions.size(); ++i) {
        auto& r = s.regions[i];
        const std::string pointer = at("/regions", i);
        r.material_index = material_index(s, r.material, at(pointer, "material"));
        check_shape(s, r.shape, at(pointer, "shape"));
        if (r.pressure.is_expression()) check_expression(r.pressure.expression, at(pointer, "pressure"), dim);
        if (r.temperature.is_expression()) check_expression(r.temperature.expression, at(pointer, "temperature"), dim);
        for (int k = 0; k < dim; ++k) {
            const auto& v = r.velocity[static_cast<std::size_t>(k)];
            if (v.is_expression()) check_expression(v.expression, at(at(pointer, "velocity"), static_cast<std::size_t>(k)), dim);
        }
        check_tiling(s, r, pointer);
    }
}

// The materials the file's particles are mapped to must exist (their indices are kept for the import).
void check_initial_conditions(Scenario& s) {
    if (!s.initial_conditions) return;
    auto& ic = *s.initial_conditions;
    for (const auto& [id, name] : ic.material_ids)
        ic.material_index[id] = material_index(s, name, at("/initial_conditions/material_ids", std::to_string(id)));
    if (ic.material) ic.material_index_of_all = material_index(s, *ic.material, "/initial_conditions/material");
}

void check_side(const SideSpec& side, int axis, const std::string& pointer) {
    if (side.type != SideSpec::Type::wall) return;
    const auto K = static_cast<std::size_t>(axis);
    if (side.wall_velocity[K] != 0.0)
        throw SpecError(at(at(pointer, "wall_velocity"), K), "a wall moves only along itself: the component along its normal must be 0");
}

void check_boundaries(const Scenario& s) {
    for (int k = 0; k < s.dimension; ++k) {
        const auto K = static_cast<std::size_t>(k);
        const auto& b = s.boundaries[K];
        const std::string pointer = at("/boundaries", axis_keys[K]);
        const bool lower = b.lower.type == SideSpec::Type::periodic, upper = b.upper.type == SideSpec::Type::periodic;
        if (lower != upper)
            throw SpecError(at(pointer, lower ? "upper" : "lower"),
                            std::string("axis ") + axis_keys[K] + " is periodic on its " + (lower ? "lower" : "upper") +
                                " side, so it must be periodic on both");
        check_side(b.lower, k, at(pointer, "lower"));
        check_side(b.upper, k, at(pointer, "upper"));
    }
}

// A free surface lowers the EOS pressure of the particles at it to ~0 (liquids even below): DISPH divides by
// p, so it needs the positive floor of docs/physics.md ("Free surface").
void check_free_surface(const Scenario& s) {
    if (s.numerics.scheme == Scheme::ssph || s.numerics.pressure_floor > 0.0) return;
    for (int k = 0; k < s.dimension; ++k) {
        const auto& b = s.boundaries[static_cast<std::size_t>(k)];
        if (b.lower.type == SideSpec::Type::free_surface || b.upper.type == SideSpec::Type::free_surface)
            throw SpecError("/numerics/pressure_floor",
                            "a free surface with a DISPH scheme needs a positive pressure floor (e.g. 1e5 Pa)");
    }
}

// The corrected gradients enter the continuity equation, so only a continuity scheme can use them: ③ (④ with
// them reaches a negative density in the moving pressure-equilibrium square, docs/rti.md). The grad-h terms
// of an adaptive h are not corrected (the energy would no longer match the pressure work).
void check_gradient_correction(const Scenario& s) {
    if (!s.numerics.gradient_correction) return;
    if (s.numerics.scheme != Scheme::disph_smoothed)
        throw SpecError("/numerics/gradient_correction", "needs scheme disph-smoothed");
    if (s.numerics.smoothing_length != NumericsSpec::SmoothingLength::fixed)
        throw SpecError("/numerics/gradient_correction", "needs smoothing_length fixed");
}

// The term is added to the continuity equation: the other schemes have none (their ρ follows the positions).
void check_density_diffusion(const Scenario& s) {
    if (s.numerics.density_diffusion > 0.0 && !has_continuity_equation(s.numerics.scheme))
        throw SpecError("/numerics/density_diffusion",
                        "needs a continuity scheme (disph-smoothed or disph-raw): ssph and disph-iterative compute the "
                        "density from the particle positions");
}

void check_run_length(const Scenario& s) {
    if (!(s.stop.time > 0.0) && s.stop.steps == 0)
        throw SpecError("/stop", "give a stop condition: time > 0 or steps > 0");
    for (std::size_t i = 1; i < s.output.times.size(); ++i)
        if (s.output.times[i] < s.output.times[i - 1])
            throw SpecError(at("/output/times", i), "output times must be in ascending order");
    // Each output time is a snapshot file; a long /stop/time (say, a stand-in while /stop/steps ends the run)
    // with a short interval would otherwise ask for billions of them.
    constexpr double max_snapshots = 100000;
    if (s.output.interval > 0.0 && s.stop.time / s.output.interval > max_snapshots)
        throw SpecError("/output/interval", "gives " + number(std::floor(s.stop.time / s.output.interval)) +
                                                " snapshots up to /stop/time = " + number(s.stop.time) + " s; at most " +
                                                number(max_snapshots) + " (raise the interval, or set it to 0)");
}

}  // namespace

void check_semantics(Scenario& s) {
    check_source(s);
    check_names(s);
    check_domain(s);
    check_materials(s);
    check_boundaries(s);
    check_regions(s);
    check_initial_conditions(s);
    check_column(s);
    check_free_surface(s);
    check_gradient_correction(s);
    check_density_diffusion(s);
    check_run_length(s);
}

}  // namespace disph::detail

namespace disph {

bool is_printable_name(std::string_view name) {
    return std::none_of(name.begin(), name.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; });
}

}  // namespace disph
