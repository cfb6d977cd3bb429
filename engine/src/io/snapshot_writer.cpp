#include "disph/io/atomic_file.hpp"
#include "disph/io/hdf5_attributes.hpp"
#include "disph/io/hdf5_datasets.hpp"
#include "disph/io/snapshot.hpp"
#include "disph/io/snapshot_fields.hpp"
#include "disph/version.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <type_traits>

namespace disph::io {

namespace {

using h5::Handle;

#if defined(__clang__)
constexpr const char* compiler = "clang " __clang_version__;
#elif defined(__GNUC__)
constexpr const char* compiler = "GCC " __VERSION__;
#else
constexpr const char* compiler = "unknown";
#endif

// The largest string stored as an attribute; longer ones go to a dataset (object header messages are < 64 KiB).
constexpr std::size_t max_string_attribute = 60000;

// The string /numerics/KEY of the spec, or "" when the spec or the key is missing.
std::string numerics_string(const std::string& parameters_json, const char* key) {
    const auto spec = nlohmann::json::parse(parameters_json, nullptr, false);
    if (!spec.is_object()) return {};
    const auto numerics = spec.find("numerics");
    if (numerics == spec.end() || !numerics->is_object()) return {};
    const auto value = numerics->find(key);
    return value != numerics->end() && value->is_string() ? value->get<std::string>() : std::string();
}

bool pbar_is_density(const std::string& parameters_json) {
    return numerics_string(parameters_json, "scheme") == "ssph";
}

std::string join_material_names(const std::vector<std::string>& names, const std::string& where) {
    std::string joined;
    for (const auto& name : names) {
        if (name.find(',') != std::string::npos)
            throw std::runtime_error(where + ": material name \"" + name + "\" contains a comma");
        if (!joined.empty()) joined += ',';
        joined += name;
    }
    return joined;
}

void write_unit_attributes(hid_t dset, const FieldInfo& f, const std::string& where) {
    const std::array<float, 5> exponents = {f.units.M, f.units.L, f.units.t, f.units.I, f.units.T};
    for (std::size_t k = 0; k < exponents.size(); ++k)
        h5::write_attribute<float>(dset, std::string(exponent_attribute_names[k]), {exponents[k]}, where);
    h5::write_attribute<float>(dset, "a-scale exponent", {0.0f}, where);
    h5::write_attribute<float>(dset, "h-scale exponent", {0.0f}, where);
    const double factor = cgs_conversion_factor(f.units);
    h5::write_attribute<double>(dset, std::string(conversion_attribute_name), {factor}, where);
    h5::write_attribute<double>(dset, "Conversion factor to physical CGS (including cosmological corrections)",
                                {factor}, where);
    h5::write_attribute<std::int32_t>(dset, "Value stored as physical", {1}, where);
    h5::write_attribute<std::int32_t>(dset, "Property can be converted to comoving", {0}, where);
    h5::write_string_attribute(dset, "Description", f.description, where);
}

template <int Dim>
void write_particle_group(hid_t file, std::string_view group, const Particles<Dim>& p, std::size_t begin,
                          std::size_t end, int compression, bool pbar_density, const std::string& file_where) {
    const std::string group_where = file_where + ":/" + std::string(group);
    Handle g = h5::create_group(file, std::string(group), group_where);
    const std::size_t n = end - begin;
    for_each_field(p, pbar_density, [&](const FieldInfo& f, const auto& member) {
        using T = typename std::decay_t<decltype(member)>::value_type;
        const std::string name(f.name);
        const std::string where = group_where + "/" + name;
        if (!member.empty() && member.size() != p.size())
            throw std::runtime_error(where + ": field has " + std::to_string(member.size()) + " entries for " +
                                     std::to_string(p.size()) + " particles");
        Handle dset;
        if constexpr (std::is_same_v<T, Vec<Dim>>) {
            std::vector<double> rows(3 * n, 0.0);
            if (!member.empty())
                for (std::size_t i = 0; i < n; ++i)
                    for (int k = 0; k < Dim; ++k) rows[3 * i + static_cast<std::size_t>(k)] = member[begin + i][k];
            dset = h5::write_rows(g.get(), name, h5::file_type<double>(), h5::native_type<double>(), n, 3,
                                  rows.data(), compression, where);
        } else {
            std::vector<T> zeros;
            const T* data = member.data() + begin;
            if (member.empty()) {
                zeros.assign(n, T{});
                data = zeros.data();
            }
            dset = h5::write_rows(g.get(), name, h5::file_type<T>(), h5::native_type<T>(), n, 0, data, compression,
                                  where);
        }
        write_unit_attributes(dset.get(), f, where);
    });
}

void write_header(hid_t file, const SnapshotInfo& info, int dim, std::size_t n_fluid, std::size_t n_wall,
                  const std::string& file_where) {
    const std::string where = file_where + ":/Header";
    Handle g = h5::create_group(file, "Header", where);
    std::array<double, 3> box_size{};
    for (std::size_t k = 0; k < 3; ++k) box_size[k] = info.box_hi[k] - info.box_lo[k];
    // yt takes its domain from BoxSize and cannot index an axis of zero width: a 2-D snapshot's z extent is the
    // larger in-plane one (the particles stay at z = 0, and BoxLow/BoxHigh keep z = 0).
    if (dim == 2) box_size[2] = std::max(box_size[0], box_size[1]);
    h5::write_attribute<double>(g.get(), "BoxSize", std::span<const double>(box_size), where);
    h5::write_attribute<double>(g.get(), "BoxLow", std::span<const double>(info.box_lo), where);
    h5::write_attribute<double>(g.get(), "BoxHigh", std::span<const double>(info.box_hi), where);
    h5::write_attribute<double>(g.get(), "Time", {info.time}, where);
    if (info.thermal_integrated) h5::write_attribute<double>(g.get(), "ThermalEnergyIntegrated", {*info.thermal_integrated}, where);
    if (info.thermal_rate) h5::write_attribute<double>(g.get(), "ThermalEnergyRate", {*info.thermal_rate}, where);
    if (info.closed_volume) h5::write_attribute<double>(g.get(), "ClosedVolume", {*info.closed_volume}, where);
    if (info.pressure_reference) h5::write_attribute<double>(g.get(), "PressureReference", {*info.pressure_reference}, where);
    h5::write_attribute<std::int32_t>(g.get(), "Dimension", {dim}, where);
    h5::write_attribute<double>(g.get(), "Redshift", {0.0}, where);
    h5::write_attribute<double>(g.get(), "Scale-factor", {1.0}, where);

    std::array<std::int64_t, 6> this_file{};
    this_file[0] = static_cast<std::int64_t>(n_fluid);
    this_file[wall_type] = static_cast<std::int64_t>(n_wall);
    std::array<std::uint32_t, 6> total{}, high{};
    std::array<std::int32_t, 6> can_have{};
    for (std::size_t k = 0; k < 6; ++k) {
        const auto count = static_cast<std::uint64_t>(this_file[k]);
        total[k] = static_cast<std::uint32_t>(count & 0xffffffffu);
        high[k] = static_cast<std::uint32_t>(count >> 32);
        can_have[k] = count > 0 || k == 0 ? 1 : 0;
    }
    h5::write_attribute<std::int64_t>(g.get(), "NumPart_ThisFile", std::span<const std::int64_t>(this_file), where);
    h5::write_attribute<std::uint32_t>(g.get(), "NumPart_Total", std::span<const std::uint32_t>(total), where);
    h5::write_attribute<std::uint32_t>(g.get(), "NumPart_Total_HighWord", std::span<const std::uint32_t>(high), where);
    const std::array<double, 6> mass_table{};
    h5::write_attribute<double>(g.get(), "MassTable", std::span<const double>(mass_table), where);
    const std::array<std::uint32_t, 6> entropy_flags{};
    h5::write_attribute<std::uint32_t>(g.get(), "Flag_Entropy_ICs", std::span<const std::uint32_t>(entropy_flags),
                                       where);
    h5::write_attribute<std::int32_t>(g.get(), "NumFilesPerSnapshot", {1}, where);
    h5::write_attribute<std::int32_t>(g.get(), "CanHaveTypes", std::span<const std::int32_t>(can_have), where);

    const std::array<std::int32_t, 3> periodic = {info.periodic[0] ? 1 : 0, info.periodic[1] ? 1 : 0,
                                                  info.periodic[2] ? 1 : 0};
    h5::write_attribute<std::int32_t>(g.get(), "Periodic", std::span<const std::int32_t>(periodic), where);
    h5::write_string_attribute(g.get(), "Code", header_code_name, where);
    h5::write_string_attribute(g.get(), "RunName", info.run_name, where);
    h5::write_attribute<std::uint64_t>(g.get(), "Step", {info.step}, where);
    h5::write_attribute<std::int32_t>(g.get(), "SnapshotIndex", {info.index}, where);
    h5::write_string_attribute(g.get(), "OutputType", "FullVolume", where);
    h5::write_string_attribute(g.get(), "MaterialNames", join_material_names(info.material_names, where), where);
}

void write_unit_group(hid_t file, const std::string& name, const std::string& file_where) {
    const std::string where = file_where + ":/" + name;
    Handle g = h5::create_group(file, name, where);
    for (std::size_t k = 0; k < unit_attribute_names.size(); ++k)
        h5::write_attribute<double>(g.get(), std::string(unit_attribute_names[k]), {unit_values_in_cgs[k]}, where);
}

// The groups SWIFT writes about a run and yt's SWIFT frontend opens (it fails on a missing one): a
// non-cosmological run, periodic (RuntimePars) only where every axis of the run is, the scheme and kernel.
void write_swift_run_groups(hid_t file, const SnapshotInfo& info, int dim, const std::string& file_where) {
    {
        const std::string where = file_where + ":/RuntimePars";
        Handle g = h5::create_group(file, "RuntimePars", where);
        bool periodic = true;
        for (int k = 0; k < dim; ++k) periodic = periodic && info.periodic[static_cast<std::size_t>(k)];
        h5::write_attribute<std::int32_t>(g.get(), "PeriodicBoundariesOn", {periodic ? 1 : 0}, where);
    }
    {
        const std::string where = file_where + ":/Policy";
        Handle g = h5::create_group(file, "Policy", where);
        h5::write_attribute<std::int32_t>(g.get(), "cosmological integration", {0}, where);
        h5::write_attribute<std::int32_t>(g.get(), "hydro", {1}, where);
        h5::write_attribute<std::int32_t>(g.get(), "self gravity", {0}, where);
    }
    {
        const std::string where = file_where + ":/Cosmology";
        Handle g = h5::create_group(file, "Cosmology", where);
        h5::write_attribute<std::int32_t>(g.get(), "Cosmological run", {0}, where);
    }
    {
        const std::string where = file_where + ":/HydroScheme";
        Handle g = h5::create_group(file, "HydroScheme", where);
        h5::write_string_attribute(g.get(), "Scheme", numerics_string(info.parameters_json, "scheme"), where);
        h5::write_string_attribute(g.get(), "Kernel function", numerics_string(info.parameters_json, "kernel"),
                                   where);
        h5::write_attribute<std::int32_t>(g.get(), "Dimension", {dim}, where);
    }
    h5::create_group(file, "SubgridScheme", file_where + ":/SubgridScheme");  // empty: no subgrid physics
}

void write_metadata_groups(hid_t file, const SnapshotInfo& info, int dim, const std::string& file_where) {
    write_unit_group(file, "Units", file_where);
    write_unit_group(file, "InternalCodeUnits", file_where);
    write_swift_run_groups(file, info, dim, file_where);
    {
        const std::string where = file_where + ":/Parameters";
        Handle g = h5::create_group(file, "Parameters", where);
        const std::string& spec = info.parameters_json.empty() ? std::string("{}") : info.parameters_json;
        if (spec.size() <= max_string_attribute)
            h5::write_string_attribute(g.get(), "spec_json", spec, where);
        else
            h5::write_string_dataset(g.get(), "spec_json", spec, where + "/spec_json");
    }
    {
        const std::string where = file_where + ":/Code";
        Handle g = h5::create_group(file, "Code", where);
        h5::write_string_attribute(g.get(), "Code", code_name, where);
        h5::write_string_attribute(g.get(), "version", info.code_version.empty() ? code_version : info.code_version,
                                   where);
        h5::write_string_attribute(g.get(), "HDF5 library version", H5_VERS_INFO, where);
        h5::write_string_attribute(g.get(), "Compiler", compiler, where);
    }
}

}  // namespace

template <int Dim>
void write_snapshot(const std::filesystem::path& file, const Particles<Dim>& p, const SnapshotInfo& info) {
    const std::string file_where = file.string();
    if (p.n_fluid > p.size())
        throw std::runtime_error(file_where + ": n_fluid " + std::to_string(p.n_fluid) + " exceeds the " +
                                 std::to_string(p.size()) + " particles");
    const bool pbar_density = pbar_is_density(info.parameters_json);
    std::vector<char> image;
    {
        Handle f = h5::create_memory_file(file_where);
        write_header(f.get(), info, Dim, p.n_fluid, p.n_wall(), file_where);
        write_metadata_groups(f.get(), info, Dim, file_where);
        write_particle_group(f.get(), fluid_group, p, 0, p.n_fluid, info.compression, pbar_density, file_where);
        if (p.n_wall() > 0)
            write_particle_group(f.get(), wall_group, p, p.n_fluid, p.size(), info.compression, pbar_density, file_where);
        image = h5::file_image(f.get(), file_where);
        h5::check(f.close(), file_where, "cannot close file");
    }
    write_text_atomically(file, std::string_view(image.data(), image.size()));
}

std::string snapshot_file_name(int index) {
    char name[32];
    std::snprintf(name, sizeof name, "snapshot_%04d.hdf5", index);
    return name;
}

template void write_snapshot<2>(const std::filesystem::path&, const Particles<2>&, const SnapshotInfo&);
template void write_snapshot<3>(const std::filesystem::path&, const Particles<3>&, const SnapshotInfo&);

}  // namespace disph::io
