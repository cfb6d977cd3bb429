// Fluid particles from the scenario's regions, and the EOS of each material.
#include "disph/scenario/builder.hpp"

#include "disph/scenario/expression.hpp"
#include "disph/scenario/hydrostatic.hpp"
#include "disph/scenario/lattice.hpp"
#include "disph/scenario/relaxation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

namespace disph {

namespace {

std::string region_pointer(std::size_t i) { return "/regions/" + std::to_string(i); }

template <int Dim>
std::array<double, 3> xyz(const Vec<Dim>& p) {
    std::array<double, 3> a{};
    for (int k = 0; k < Dim; ++k) a[static_cast<std::size_t>(k)] = p[k];
    return a;
}

std::string fmt(double v) {
    std::ostringstream os;
    os.precision(8);
    os << v;
    return os.str();
}

std::string where(const std::array<double, 3>& p, int dim) {
    std::ostringstream os;
    os.precision(8);
    os << "(";
    for (int k = 0; k < dim; ++k) os << (k ? ", " : "") << p[static_cast<std::size_t>(k)];
    os << ")";
    return os.str();
}

// A region's shape as a point test and the box that bounds it, with the lattice anchor.
template <int Dim>
class RegionShape {
  public:
    RegionShape(const Scenario& s, const RegionSpec& r)
        : spec_(r.shape), bottom_(r.shape.bottom, Dim, Dim - 1), top_(r.shape.top, Dim, Dim - 1), stretch_(region_stretch(s, r)) {
        const Vec<Dim> dmin = vec<Dim>(s.domain_min), dmax = vec<Dim>(s.domain_max);
        origin_ = vec<Dim>(region_anchor(s, r));
        switch (spec_.type) {
            case ShapeSpec::Type::box: lo_ = vec<Dim>(spec_.min); hi_ = vec<Dim>(spec_.max); break;
            case ShapeSpec::Type::layer: lo_ = dmin; hi_ = dmax; break;
            case ShapeSpec::Type::sphere:
                for (int k = 0; k < Dim; ++k) {
                    const double c = spec_.center[static_cast<std::size_t>(k)];
                    lo_[k] = std::max(c - spec_.radius, dmin[k]);
                    hi_[k] = std::min(c + spec_.radius, dmax[k]);
                }
                break;
        }
        for (int k = 0; k < Dim; ++k) {
            lo_[k] = std::max(lo_[k], dmin[k]);
            hi_[k] = std::min(hi_[k], dmax[k]);
        }
    }

    bool contains(const Vec<Dim>& p) const {
        switch (spec_.type) {
            case ShapeSpec::Type::box:
                for (int k = 0; k < Dim; ++k)
                    if (p[k] < spec_.min[static_cast<std::size_t>(k)] || p[k] >= spec_.max[static_cast<std::size_t>(k)]) return false;
                return true;
            case ShapeSpec::Type::sphere: {
                double r2 = 0.0;
                for (int k = 0; k < Dim; ++k) {
                    const double d = p[k] - spec_.center[static_cast<std::size_t>(k)];
                    r2 += d * d;
                }
                return r2 < spec_.radius * spec_.radius;
            }
            case ShapeSpec::Type::layer: {
                const auto a = xyz(p);
                return bottom_(a) <= p[Dim - 1] && p[Dim - 1] < top_(a);
            }
        }
        return false;
    }

    // Heights at which the vertical line through xyz may cross this shape's boundary.
    std::vector<double> boundary_heights(const std::array<double, 3>& xyz) const {
        constexpr auto z = static_cast<std::size_t>(Dim - 1);
        switch (spec_.type) {
            case ShapeSpec::Type::box: return {spec_.min[z], spec_.max[z]};
            case ShapeSpec::Type::layer: return {bottom_(xyz), top_(xyz)};
            case ShapeSpec::Type::sphere: {
                double d2 = 0.0;
                for (std::size_t k = 0; k < z; ++k) d2 += (xyz[k] - spec_.center[k]) * (xyz[k] - spec_.center[k]);
                const double r2 = spec_.radius * spec_.radius;
                if (d2 >= r2) return {};
                return {spec_.center[z] - std::sqrt(r2 - d2), spec_.center[z] + std::sqrt(r2 - d2)};
            }
        }
        return {};
    }

    std::vector<Vec<Dim>> candidates(const RegionSpec& r) const {
        auto points = lattice_points<Dim>(r.lattice, r.spacing, origin_, lo_, hi_, stretch_);
        std::erase_if(points, [&](const Vec<Dim>& p) { return !contains(p); });
        return points;
    }

    // The volume per point of the region's lattice [m^D].
    double point_volume(const RegionSpec& r) const {
        return lattice_volume(Dim, r.lattice, r.spacing) * stretch_[0] * stretch_[1] * stretch_[2];
    }

  private:
    ShapeSpec spec_;
    ScalarField bottom_, top_;
    LatticeStretch stretch_;
    Vec<Dim> origin_{}, lo_{}, hi_{};
};

// The initial fields of one region, evaluated at particle positions.
template <int Dim>
struct RegionFields {
    ScalarField P, T;
    std::vector<ScalarField> v;
    double rho_constant = 0.0;  // > 0 when P and T are constants: one EOS inversion serves the region

    explicit RegionFields(const RegionSpec& r) : P(r.pressure, Dim), T(r.temperature, Dim) {
        for (int k = 0; k < Dim; ++k) v.emplace_back(r.velocity[static_cast<std::size_t>(k)], Dim);
    }
};

// The hydrostatic columns of a scene, one per horizontal position, integrated when first asked for.
// Every hydrostatic region shares the reference of the first one (semantics.cpp checks they agree).
template <int Dim>
class Columns {
  public:
    Columns(const Scenario& s, const std::vector<RegionShape<Dim>>& shapes, std::vector<RegionFields<Dim>>& fields,
            const std::vector<std::unique_ptr<eos::Eos>>& eos)
        : s_(s), shapes_(shapes), fields_(fields), eos_(eos) {
        const auto it = std::find_if(s.regions.begin(), s.regions.end(), [](const RegionSpec& r) { return r.hydrostatic.has_value(); });
        if (it == s.regions.end()) return;
        constexpr auto z = static_cast<std::size_t>(Dim - 1);
        setup_.dim = Dim;
        setup_.g_z = s.physics.gravity[z];
        setup_.p_ref = it->hydrostatic->pressure;
        setup_.z_ref = it->hydrostatic->height;
        setup_.T_ref = it->adiabatic;
        setup_.z_lo = s.domain_min[z];
        setup_.z_hi = s.domain_max[z];
        double dx = std::numeric_limits<double>::infinity();
        for (const auto& r : s.regions) dx = std::min(dx, r.spacing);
        setup_.dz_max = 0.125 * dx;
    }

    HydrostaticColumn::Value at(const std::array<double, 3>& xyz) {
        std::array<double, 2> key{xyz[0], Dim == 3 ? xyz[1] : 0.0};
        auto it = columns_.find(key);
        if (it == columns_.end()) {
            std::vector<double> breaks;
            for (const auto& shape : shapes_) {
                const auto b = shape.boundary_heights(xyz);
                breaks.insert(breaks.end(), b.begin(), b.end());
            }
            it = columns_.emplace(key, HydrostaticColumn(setup_, xyz, breaks, [&](const std::array<double, 3>& p) { return medium_at(p); })).first;
        }
        return it->second.at(xyz[static_cast<std::size_t>(Dim - 1)]);
    }

  private:
    // The medium of the last region holding the point (later regions replace earlier ones), or empty space.
    ColumnMedium medium_at(const std::array<double, 3>& xyz) const {
        for (std::size_t i = shapes_.size(); i-- > 0;) {
            if (!shapes_[i].contains(vec<Dim>(xyz))) continue;
            const RegionSpec& r = s_.regions[i];
            ScalarField* T = &fields_[i].T;
            return {eos_[static_cast<std::size_t>(r.material_index)].get(), r.adiabatic.has_value(),
                    [T](const std::array<double, 3>& p) { return (*T)(p); }};
        }
        return {};
    }

    const Scenario& s_;
    const std::vector<RegionShape<Dim>>& shapes_;
    std::vector<RegionFields<Dim>>& fields_;
    const std::vector<std::unique_ptr<eos::Eos>>& eos_;
    HydrostaticColumn::Setup setup_;
    std::map<std::array<double, 2>, HydrostaticColumn> columns_;
};


// Relaxes the points of the regions with the relaxed lattice (relaxation.hpp): each stays inside its region and
// outside the later regions that replace it; wall faces mirror them.
template <int Dim>
void relax_regions(const Scenario& s, const std::vector<RegionShape<Dim>>& shapes, const std::vector<std::size_t>& owner,
                   std::vector<Vec<Dim>>& points) {
    RelaxationSetup<Dim> setup;
    double dx = std::numeric_limits<double>::infinity();
    for (const auto& r : s.regions)
        if (r.lattice == Lattice::relaxed) dx = std::min(dx, r.spacing);
    if (!std::isfinite(dx)) return;
    for (int k = 0; k < Dim; ++k) {
        const auto& b = s.boundaries[static_cast<std::size_t>(k)];
        setup.box.lo[k] = s.domain_min[static_cast<std::size_t>(k)];
        setup.box.hi[k] = s.domain_max[static_cast<std::size_t>(k)];
        setup.box.periodic[k] = b.lower.type == SideSpec::Type::periodic;
        setup.mirror[k] = {b.lower.type == SideSpec::Type::wall, b.upper.type == SideSpec::Type::wall};
    }
    setup.dx = dx;
    setup.h_factor = s.numerics.h_factor;
    setup.kernel = s.numerics.kernel;
    std::vector<char> movable(points.size());
    for (std::size_t p = 0; p < points.size(); ++p) movable[p] = s.regions[owner[p]].lattice == Lattice::relaxed;
    const auto keep = [&](std::size_t p, const Vec<Dim>& x) {
        for (int k = 0; k < Dim; ++k)
            if (x[k] < setup.box.lo[k] || x[k] >= setup.box.hi[k]) return false;
        if (!shapes[owner[p]].contains(x)) return false;
        for (std::size_t later = owner[p] + 1; later < shapes.size(); ++later)
            if (shapes[later].contains(x)) return false;
        return true;
    };
    relax_points<Dim>(points, movable, keep, setup);
}

}  // namespace

std::vector<std::unique_ptr<eos::Eos>> make_materials(const Scenario& s) {
    std::vector<std::unique_ptr<eos::Eos>> out;
    for (std::size_t i = 0; i < s.materials.size(); ++i) {
        try {
            out.push_back(eos::make_eos(s.materials[i].eos));
        } catch (const std::exception& err) {
            throw SpecError("/materials/" + std::to_string(i) + "/eos", err.what());
        }
    }
    return out;
}

double density(const eos::Eos& eos, double P, double T, const std::string& pointer, const std::string& at) {
    if (!std::isfinite(P) || P < 0.0)
        throw SpecError(pointer + "/pressure", "the pressure at " + at + " is " + fmt(P) + " (must be >= 0)");
    if (!std::isfinite(T) || !(T > 0.0))
        throw SpecError(pointer + "/temperature", "the temperature at " + at + " is " + fmt(T) + " (must be > 0)");
    double rho = 0.0;
    try {
        rho = eos.rho_from_PT(P, T);
    } catch (const std::exception& err) {
        throw SpecError(pointer, "no density for P = " + fmt(P) + " Pa, T = " + fmt(T) + " K at " + at +
                                     ": " + err.what());
    }
    if (!std::isfinite(rho) || !(rho > 0.0))
        throw SpecError(pointer, "the EOS gives density " + fmt(rho) + " at " + at);
    return rho;
}

template <int Dim>
Particles<Dim> build_fluid(const Scenario& s, const std::vector<std::unique_ptr<eos::Eos>>& eos_per_material) {
    if (s.dimension != Dim) throw std::invalid_argument("build_fluid: the scenario is " + std::to_string(s.dimension) + "-D");
    if (eos_per_material.size() != s.materials.size())
        throw std::invalid_argument("build_fluid: one EOS per material is needed");
    if (s.regions.empty()) throw std::invalid_argument("build_fluid: the scenario has no regions (its particles come from a file)");
    for (const auto& r : s.regions)
        if (r.material_index < 0 || static_cast<std::size_t>(r.material_index) >= eos_per_material.size())
            throw std::invalid_argument("build_fluid: region material index out of range (parse the scenario first)");

    std::vector<Vec<Dim>> points;
    std::vector<std::size_t> owner;  // region index of each point
    std::vector<RegionShape<Dim>> shapes;
    for (std::size_t i = 0; i < s.regions.size(); ++i) {
        const RegionSpec& r = s.regions[i];
        const RegionShape<Dim>& shape = shapes.emplace_back(s, r);
        auto fresh = shape.candidates(r);
        if (fresh.empty())
            throw SpecError(region_pointer(i) + "/spacing", "the region holds no lattice point: the spacing is too large for its shape");
        std::size_t kept = 0;
        for (std::size_t p = 0; p < points.size(); ++p) {
            if (shape.contains(points[p])) continue;  // a later region replaces earlier ones where they overlap
            points[kept] = points[p];
            owner[kept++] = owner[p];
        }
        points.resize(kept);
        owner.resize(kept);
        points.insert(points.end(), fresh.begin(), fresh.end());
        owner.insert(owner.end(), fresh.size(), i);
    }

    relax_regions(s, shapes, owner, points);

    std::vector<RegionFields<Dim>> fields;
    for (std::size_t i = 0; i < s.regions.size(); ++i) {
        fields.emplace_back(s.regions[i]);
        auto& f = fields.back();
        if (!s.regions[i].hydrostatic && f.P.is_constant() && f.T.is_constant()) {
            const auto& eos = *eos_per_material[static_cast<std::size_t>(s.regions[i].material_index)];
            f.rho_constant = density(eos, s.regions[i].pressure.value, s.regions[i].temperature.value, region_pointer(i), "every point");
        }
    }

    Columns<Dim> columns(s, shapes, fields, eos_per_material);
    Particles<Dim> out;
    const std::size_t n = points.size();
    out.resize(n);
    out.n_fluid = n;
    for (auto& a : out.a) a = Vec<Dim>{};
    for (auto* f : out.scalar_fields()) std::fill(f->begin(), f->end(), 0.0);
    for (std::size_t p = 0; p < n; ++p) {
        const std::size_t i = owner[p];
        const RegionSpec& r = s.regions[i];
        const auto& f = fields[i];
        const auto at = xyz(points[p]);
        double P = f.P(at), T = f.T(at);
        if (r.hydrostatic) {
            try {
                const HydrostaticColumn::Value c = columns.at(at);
                P = c.P;
                T = c.T;
            } catch (const std::runtime_error& err) {
                throw SpecError(region_pointer(i) + "/pressure/hydrostatic", err.what());
            }
        }
        const double rho = f.rho_constant > 0.0 ? f.rho_constant
                                                : density(*eos_per_material[static_cast<std::size_t>(r.material_index)], P, T,
                                                          region_pointer(i), where(at, Dim));
        const double V = shapes[i].point_volume(r);
        out.x[p] = points[p];
        for (int k = 0; k < Dim; ++k) {
            out.v[p][k] = f.v[static_cast<std::size_t>(k)](at);
            if (!std::isfinite(out.v[p][k]))
                throw SpecError(region_pointer(i) + "/velocity/" + std::to_string(k), "the velocity at " + where(at, Dim) + " is not finite");
        }
        out.P[p] = P;
        out.T[p] = T;
        out.rho[p] = rho;
        out.m[p] = rho * V;
        out.h[p] = s.numerics.h_factor * lattice_mean_spacing(Dim, r.lattice, r.spacing, V);
        out.material[p] = r.material_index;
        out.id[p] = p;
    }
    return out;
}

template Particles<2> build_fluid<2>(const Scenario&, const std::vector<std::unique_ptr<eos::Eos>>&);
template Particles<3> build_fluid<3>(const Scenario&, const std::vector<std::unique_ptr<eos::Eos>>&);

}  // namespace disph
