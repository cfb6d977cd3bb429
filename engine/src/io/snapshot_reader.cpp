#include "disph/io/hdf5_attributes.hpp"
#include "disph/io/hdf5_datasets.hpp"
#include "disph/io/snapshot.hpp"
#include "disph/io/snapshot_fields.hpp"

#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace disph::io {

namespace {

using h5::Handle;

std::vector<std::string> split_material_names(const std::vector<std::string>& elements) {
    if (elements.size() != 1) return elements;
    std::vector<std::string> names;
    if (elements.front().empty()) return names;
    std::stringstream in(elements.front());
    for (std::string name; std::getline(in, name, ',');) names.push_back(name);
    return names;
}

template <class T>
bool read_optional(hid_t loc, const char* name, T& value, const std::string& where) {
    if (!h5::has_attribute(loc, name)) return false;
    const auto values = h5::read_attribute<T>(loc, name, where);
    if (values.empty()) throw std::runtime_error(where + " attribute \"" + name + "\": empty");
    value = values.front();
    return true;
}

// The file's units in cgs (M, L, t, I, T) from /Units; SI when the group is absent.
std::array<double, 5> file_units(hid_t file, const std::string& file_where) {
    std::array<double, 5> units = unit_values_in_cgs;
    if (!h5::has_link(file, "Units")) return units;
    const std::string where = file_where + ":/Units";
    Handle group = h5::open_group(file, "Units", where);
    for (std::size_t k = 0; k < units.size(); ++k) {
        const std::string name(unit_attribute_names[k]);
        if (!h5::has_attribute(group.get(), name))
            throw std::runtime_error(where + ": missing attribute \"" + name + "\"");
        read_optional(group.get(), name.c_str(), units[k], where);
        if (!(units[k] > 0.0) || !std::isfinite(units[k]))
            throw std::runtime_error(where + " attribute \"" + name + "\": must be a positive number");
    }
    return units;
}

// The factor that turns a value of these unit exponents in the file's units into SI.
double to_si(const std::array<double, 5>& units, const UnitExponents& e) {
    const std::array<float, 5> powers = {e.M, e.L, e.t, e.I, e.T};
    double factor = 1.0;
    for (std::size_t k = 0; k < units.size(); ++k)
        if (powers[k] != 0.0f && units[k] != unit_values_in_cgs[k])
            factor *= std::pow(units[k] / unit_values_in_cgs[k], static_cast<double>(powers[k]));
    return factor;
}

// Number of columns of /PartType0/Coordinates, or 0 when it is missing or not [N, cols].
std::size_t coordinate_columns(hid_t file, const std::string& file_where) {
    const std::string name = std::string(fluid_group) + "/Coordinates";
    if (!h5::has_link(file, std::string(fluid_group)) || !h5::has_link(file, name)) return 0;
    Handle dset = h5::open_dataset(file, name, file_where + ":/" + name);
    const auto shape = h5::shape_of(dset.get(), file_where + ":/" + name);
    return shape.size() == 2 ? static_cast<std::size_t>(shape[1]) : 0;
}

SnapshotInfo read_info(hid_t file, const std::string& file_where, bool* ours) {
    SnapshotInfo info;
    const std::string where = file_where + ":/Header";
    Handle header = h5::open_group(file, "Header", where);
    const hid_t g = header.get();

    // Ours: /Code Code is "disph" (older snapshots said so in /Header Code, which now reads "SWIFT" for yt).
    const std::string header_code =
        h5::has_attribute(g, "Code") ? h5::read_string_attribute(g, "Code", where) : "";
    std::string code;
    if (h5::has_link(file, "Code")) {
        const std::string cwhere = file_where + ":/Code";
        Handle code_group = h5::open_group(file, "Code", cwhere);
        if (h5::has_attribute(code_group.get(), "Code"))
            code = h5::read_string_attribute(code_group.get(), "Code", cwhere);
        if (h5::has_attribute(code_group.get(), "version"))
            info.code_version = h5::read_string_attribute(code_group.get(), "version", cwhere);
    }
    if (ours != nullptr) *ours = code == code_name || header_code == code_name;
    read_optional(g, "Time", info.time, where);
    read_optional(g, "Step", info.step, where);
    read_optional(g, "SnapshotIndex", info.index, where);
    for (auto [name, into] : {std::pair{"ThermalEnergyIntegrated", &info.thermal_integrated},
                              std::pair{"ThermalEnergyRate", &info.thermal_rate},
                              std::pair{"ClosedVolume", &info.closed_volume},
                              std::pair{"PressureReference", &info.pressure_reference}})
        if (double v = 0.0; read_optional(g, name, v, where)) *into = v;
    if (!read_optional(g, "Dimension", info.dimension, where))
        info.dimension = coordinate_columns(file, file_where) == 2 ? 2 : 3;
    if (h5::has_attribute(g, "RunName")) info.run_name = h5::read_string_attribute(g, "RunName", where);
    if (h5::has_attribute(g, "MaterialNames"))
        info.material_names = split_material_names(h5::read_string_attribute_elements(g, "MaterialNames", where));

    if (h5::has_attribute(g, "BoxLow") && h5::has_attribute(g, "BoxHigh")) {
        const auto lo = h5::read_attribute<double>(g, "BoxLow", where);
        const auto hi = h5::read_attribute<double>(g, "BoxHigh", where);
        if (lo.size() != 3 || hi.size() != 3)
            throw std::runtime_error(where + ": BoxLow and BoxHigh must have 3 entries");
        for (std::size_t k = 0; k < 3; ++k) {
            info.box_lo[k] = lo[k];
            info.box_hi[k] = hi[k];
        }
    } else if (h5::has_attribute(g, "BoxSize")) {
        // GADGET writes one number for a cubic box, SWIFT three.
        const auto size = h5::read_attribute<double>(g, "BoxSize", where);
        for (std::size_t k = 0; k < 3; ++k) {
            if (size.size() == 1)
                info.box_hi[k] = static_cast<int>(k) < info.dimension ? size[0] : 0.0;
            else if (k < size.size())
                info.box_hi[k] = size[k];
        }
    }
    if (const double length = to_si(file_units(file, file_where), fields::coordinates.units); length != 1.0)
        for (std::size_t k = 0; k < 3; ++k) {
            info.box_lo[k] *= length;
            info.box_hi[k] *= length;
        }
    if (h5::has_attribute(g, "Periodic")) {
        const auto periodic = h5::read_attribute<std::int32_t>(g, "Periodic", where);
        for (std::size_t k = 0; k < 3 && k < periodic.size(); ++k) info.periodic[k] = periodic[k] != 0;
    }

    if (h5::has_link(file, "Parameters")) {
        const std::string pwhere = file_where + ":/Parameters";
        Handle params = h5::open_group(file, "Parameters", pwhere);
        if (h5::has_attribute(params.get(), "spec_json"))
            info.parameters_json = h5::read_string_attribute(params.get(), "spec_json", pwhere);
        else if (h5::has_link(params.get(), "spec_json"))
            info.parameters_json = h5::read_string_dataset(params.get(), "spec_json", pwhere + "/spec_json");
    }

    // The deflate level is a property of the datasets; an empty group is stored contiguous, so ask one with rows.
    info.compression = 0;
    for (const std::string_view group : {fluid_group, wall_group}) {
        const std::string name = std::string(group) + "/Coordinates";
        if (!h5::has_link(file, std::string(group)) || !h5::has_link(file, name)) continue;
        Handle dset = h5::open_dataset(file, name, file_where + ":/" + name);
        const auto shape = h5::shape_of(dset.get(), file_where + ":/" + name);
        if (shape.empty() || shape[0] == 0) continue;
        info.compression = h5::deflate_level(dset.get(), file_where + ":/" + name);
        break;
    }
    return info;
}

void require_numeric(hid_t dset, const std::string& where) {
    Handle type = h5::datatype_of(dset, where);
    const H5T_class_t cls = H5Tget_class(type.get());
    if (cls != H5T_INTEGER && cls != H5T_FLOAT) throw std::runtime_error(where + ": not a numeric dataset");
}

std::string shape_text(const std::vector<hsize_t>& shape) {
    std::string s = "[";
    for (std::size_t k = 0; k < shape.size(); ++k) {
        if (k > 0) s += ',';
        s += std::to_string(shape[k]);
    }
    return s + "]";
}

std::size_t count_rows(hid_t group, const std::string& group_where) {
    const std::string where = group_where + "/Coordinates";
    if (!h5::has_link(group, "Coordinates")) throw std::runtime_error(where + ": missing required dataset");
    Handle dset = h5::open_dataset(group, "Coordinates", where);
    const auto shape = h5::shape_of(dset.get(), where);
    if (shape.empty()) throw std::runtime_error(where + ": scalar dataset, expected [N,3]");
    return static_cast<std::size_t>(shape[0]);
}

// The dataset that holds a field: its own name, or GADGET's singular MaterialID.
std::optional<std::string> dataset_of(hid_t group, const FieldInfo& f) {
    const std::string name(f.name);
    if (h5::has_link(group, name)) return name;
    if (name == fields::material_ids.name && h5::has_link(group, "MaterialID")) return std::string("MaterialID");
    return std::nullopt;
}

struct GroupRead {
    bool all_required = false;           // a disph file: every field
    double table_mass = 0.0;             // /Header MassTable entry of the type
    std::array<double, 5> units{};       // file_units
    std::vector<std::string>* present = nullptr;  // the fields read, when wanted
};

template <int Dim>
void read_particle_group(hid_t group, const std::string& group_where, Particles<Dim>& p, std::size_t begin,
                         std::size_t rows, const GroupRead& how) {
    for_each_field(p, false, [&](const FieldInfo& f, auto& member) {
        using T = typename std::decay_t<decltype(member)>::value_type;
        const auto dataset = dataset_of(group, f);
        if (!dataset) {
            const std::string where = group_where + "/" + std::string(f.name);
            if (f.name == fields::masses.name && how.table_mass > 0.0) {
                const double m = how.table_mass * to_si(how.units, f.units);
                for (std::size_t i = 0; i < rows; ++i) p.m[begin + i] = m;
                if (how.present) how.present->emplace_back(f.name);
                return;
            }
            if (how.all_required || f.required_in_ic) throw std::runtime_error(where + ": missing required dataset");
            return;
        }
        const std::string& name = *dataset;
        const std::string where = group_where + "/" + name;
        if (how.present) how.present->emplace_back(f.name);
        const double factor = to_si(how.units, f.units);
        Handle dset = h5::open_dataset(group, name, where);
        require_numeric(dset.get(), where);
        const auto shape = h5::shape_of(dset.get(), where);
        if constexpr (std::is_same_v<T, Vec<Dim>>) {
            if (shape.size() != 2 || shape[0] != rows || (shape[1] != 3 && shape[1] != static_cast<hsize_t>(Dim)))
                throw std::runtime_error(where + ": shape " + shape_text(shape) + ", expected [" +
                                         std::to_string(rows) + ",3]");
            const auto cols = static_cast<std::size_t>(shape[1]);
            std::vector<double> buffer(rows * cols);
            h5::read_all(dset.get(), h5::native_type<double>(), buffer.data(), where);
            if (factor != 1.0)  // a disph file's SI values (NaN payloads too) are kept bit for bit
                for (double& value : buffer) value *= factor;
            for (std::size_t i = 0; i < rows; ++i) {
                for (int k = 0; k < Dim; ++k) member[begin + i][k] = buffer[i * cols + static_cast<std::size_t>(k)];
                for (std::size_t k = Dim; k < cols; ++k)
                    if (buffer[i * cols + k] != 0.0)
                        throw std::runtime_error(where + ": row " + std::to_string(i) +
                                                 " has a non-zero z component in a 2-D read");
            }
        } else {
            if (shape.size() != 1 || shape[0] != rows)
                throw std::runtime_error(where + ": shape " + shape_text(shape) + ", expected [" +
                                         std::to_string(rows) + "]");
            h5::read_all(dset.get(), h5::native_type<T>(), member.data() + begin, where);
            if constexpr (std::is_floating_point_v<T>)
                if (factor != 1.0)
                    for (std::size_t i = 0; i < rows; ++i) member[begin + i] *= factor;
        }
    });
}

}  // namespace

template <int Dim>
Particles<Dim> read_snapshot(const std::filesystem::path& file, SnapshotInfo* info) {
    Handle f = h5::open_file_read_only(file);
    const std::string file_where = file.string();
    bool ours = false;
    SnapshotInfo meta = read_info(f.get(), file_where, &ours);

    Handle header = h5::open_group(f.get(), "Header", file_where + ":/Header");
    if (h5::has_attribute(header.get(), "Dimension") && meta.dimension != Dim)
        throw std::runtime_error(file_where + ":/Header/Dimension: the file is " + std::to_string(meta.dimension) +
                                 "-D, expected " + std::to_string(Dim) + "-D");
    std::vector<double> mass_table(6, 0.0);
    if (h5::has_attribute(header.get(), "MassTable"))
        mass_table = h5::read_attribute<double>(header.get(), "MassTable", file_where + ":/Header");
    mass_table.resize(6, 0.0);

    const std::string fluid_where = file_where + ":/" + std::string(fluid_group);
    const std::string wall_where = file_where + ":/" + std::string(wall_group);
    Handle fluid = h5::open_group(f.get(), std::string(fluid_group), fluid_where);
    Handle walls;
    if (h5::has_link(f.get(), std::string(wall_group)))
        walls = h5::open_group(f.get(), std::string(wall_group), wall_where);
    const std::size_t n_fluid = count_rows(fluid.get(), fluid_where);
    const std::size_t n_wall = walls ? count_rows(walls.get(), wall_where) : 0;

    if (h5::has_attribute(header.get(), "NumPart_ThisFile")) {
        const auto counts = h5::read_attribute<std::int64_t>(header.get(), "NumPart_ThisFile", file_where + ":/Header");
        const auto expect = [&](std::size_t type, std::size_t rows) {
            if (type < counts.size() && counts[type] != static_cast<std::int64_t>(rows))
                throw std::runtime_error(file_where + ":/Header/NumPart_ThisFile[" + std::to_string(type) + "] is " +
                                         std::to_string(counts[type]) + " but the group has " + std::to_string(rows) +
                                         " rows");
        };
        expect(0, n_fluid);
        expect(wall_type, n_wall);
    }

    Particles<Dim> p;
    p.resize(n_fluid + n_wall);
    p.n_fluid = n_fluid;
    const std::array<double, 5> units = file_units(f.get(), file_where);
    read_particle_group(fluid.get(), fluid_where, p, 0, n_fluid, {ours, mass_table[0], units, &meta.fluid_datasets});
    if (walls) read_particle_group(walls.get(), wall_where, p, n_fluid, n_wall, {ours, mass_table[wall_type], units});

    meta.dimension = Dim;
    meta.written_by_disph = ours;
    if (info != nullptr) *info = std::move(meta);
    return p;
}

SnapshotInfo read_snapshot_info(const std::filesystem::path& file) {
    Handle f = h5::open_file_read_only(file);
    return read_info(f.get(), file.string(), nullptr);
}

template Particles<2> read_snapshot<2>(const std::filesystem::path&, SnapshotInfo*);
template Particles<3> read_snapshot<3>(const std::filesystem::path&, SnapshotInfo*);

}  // namespace disph::io
