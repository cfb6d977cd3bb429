// Completing SWIFT/GADGET initial conditions from the spec (initial_conditions.hpp).
#include "disph/sim/initial_conditions.hpp"

#include "disph/io/snapshot.hpp"
#include "disph/io/snapshot_fields.hpp"
#include "disph/sim/materials.hpp"
#include "disph/sim/summed_density.hpp"
#include "disph/sim/swift_materials.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

namespace disph {

namespace {

constexpr const char* pointer = "/initial_conditions";

struct Source {
    std::string file;
    std::vector<std::string> datasets;
    bool has(std::string_view name) const { return std::find(datasets.begin(), datasets.end(), name) != datasets.end(); }
    std::string where(std::string_view dataset) const {
        return file + ":/" + std::string(io::fluid_group) + "/" + std::string(dataset);
    }
};

template <int Dim>
std::string particle(const Particles<Dim>& p, std::size_t i) {
    return "particle " + std::to_string(i) + " (ParticleID " + std::to_string(p.id[i]) + ")";
}

template <int Dim>
void assign_materials(const Scenario& sc, const Source& src, Particles<Dim>& p) {
    const InitialConditionsSpec& ic = *sc.initial_conditions;
    if (!src.has(io::fields::material_ids.name)) {
        if (!ic.material_index_of_all && sc.materials.size() != 1)
            throw SpecError(pointer, src.where(io::fields::material_ids.name) + ": missing, and the spec has " +
                                         std::to_string(sc.materials.size()) +
                                         " materials: give /initial_conditions/material");
        std::fill_n(p.material.begin(), p.n_fluid, ic.material_index_of_all.value_or(0));
        return;
    }
    std::map<std::int32_t, int> index;  // file id -> spec material
    for (std::size_t i = 0; i < p.n_fluid; ++i) {
        const std::int32_t id = p.material[i];
        auto it = index.find(id);
        if (it == index.end()) {
            try {
                it = index.emplace(id, material_of_file_id(sc, id)).first;
            } catch (const std::invalid_argument& e) {
                throw SpecError(pointer, src.where(io::fields::material_ids.name) + ": " + particle(p, i) + ": " + e.what());
            }
        }
        p.material[i] = it->second;
    }
}

// Masses, smoothing lengths and a given density must be positive: a zero would divide the density or the kernel.
template <int Dim>
void check_positive(const Source& src, const Particles<Dim>& p) {
    for (const auto& [field, values] : {std::pair{io::fields::masses, &p.m}, std::pair{io::fields::smoothing_length, &p.h},
                                        std::pair{io::fields::density, &p.rho}}) {
        if (!src.has(field.name)) continue;
        for (std::size_t i = 0; i < p.n_fluid; ++i)
            if (const double v = (*values)[i]; !(v > 0.0) || !std::isfinite(v)) {
                std::ostringstream os;
                os << src.where(field.name) << ": " << particle(p, i) << " has " << v << ", expected a positive number";
                throw SpecError(pointer, os.str());
            }
    }
}

// The file's kernel support over its SmoothingLength; disph's h is half the support.
double support_over_h(const InitialConditionsSpec& ic, kernels::KernelType kernel, int dim) {
    using SL = InitialConditionsSpec::SmoothingLength;
    if (ic.smoothing_length == SL::disph) return 2.0;
    if (ic.smoothing_length == SL::gadget) return 1.0;
    // SWIFT's kernel_gamma (src/kernel_hydro.h) for 2-D and 3-D.
    switch (kernel) {
        case kernels::KernelType::cubic_spline: return dim == 2 ? 1.778002 : 1.825742;
        case kernels::KernelType::wendland_c2: return dim == 2 ? 1.897367 : 1.936492;
        case kernels::KernelType::wendland_c4: return dim == 2 ? 2.171239 : 2.207940;
        case kernels::KernelType::wendland_c6: return dim == 2 ? 2.415230 : 2.449490;
    }
    throw std::logic_error("support_over_h: unknown kernel");
}

template <int Dim>
void assign_temperatures(const Scenario& sc, const Source& src, Particles<Dim>& p) {
    if (src.has(io::fields::temperature.name)) return;
    if (!src.has(io::fields::internal_energy.name))
        throw SpecError(pointer, src.where(io::fields::internal_energy.name) +
                                     ": missing required dataset (the file has no Temperature either)");
    const std::vector<Material> materials = make_material_table(sc);
    for (std::size_t i = 0; i < p.n_fluid; ++i) {
        const Material& mat = materials[static_cast<std::size_t>(p.material[i])];
        try {
            p.T[i] = mat.eos->temperature_from_rho_u(p.rho[i], p.u[i]);
        } catch (const eos::RangeError& e) {
            throw SpecError(pointer, src.where(io::fields::internal_energy.name) + ": " + particle(p, i) + " of material '" +
                                         mat.name + "': " + e.what());
        }
    }
}

}  // namespace

template <int Dim>
Particles<Dim> read_initial_conditions(const Scenario& sc) {
    const std::string& file = sc.initial_conditions->file;
    io::SnapshotInfo info;
    Particles<Dim> p;
    try {
        p = io::read_snapshot<Dim>(file, &info);
    } catch (const std::runtime_error& e) {
        throw SpecError(pointer, e.what());
    }
    p.resize(p.n_fluid);  // walls come from the scenario
    if (info.written_by_disph) return p;
    const Source src{file, info.fluid_datasets};
    check_positive(src, p);
    const double h_scale = 0.5 * support_over_h(*sc.initial_conditions, sc.numerics.kernel, Dim);
    for (std::size_t i = 0; i < p.n_fluid; ++i) p.h[i] *= h_scale;
    assign_materials(sc, src, p);
    if (!src.has(io::fields::density.name)) p.rho = summed_density(sc, p);
    assign_temperatures(sc, src, p);
    return p;
}

template Particles<2> read_initial_conditions<2>(const Scenario&);
template Particles<3> read_initial_conditions<3>(const Scenario&);

}  // namespace disph
