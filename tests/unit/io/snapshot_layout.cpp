// Reads snapshots back with the plain HDF5 C API and checks the layout that h5py, yt and swiftsimio rely on.
#include "io_test_support.hpp"

#include "disph/io/snapshot.hpp"
#include "disph/io/snapshot_fields.hpp"

#include <catch2/catch.hpp>
#include <hdf5.h>

#include <string>
#include <vector>

using namespace disph;
using namespace disph::io;
using disph::io::test::ScratchDir;

namespace {

struct Shape {
    H5T_class_t cls = H5T_NO_CLASS;
    std::size_t size = 0;
    bool is_unsigned = false;
    std::vector<hsize_t> dims;  // empty for a scalar dataspace
    bool variable_string = false;
    H5T_str_t strpad = H5T_STR_ERROR;
};

struct Closer {
    hid_t id;
    herr_t (*close)(hid_t);
    ~Closer() {
        if (id >= 0) close(id);
    }
};

Shape shape_of(hid_t type, hid_t space) {
    Shape s;
    s.cls = H5Tget_class(type);
    s.size = H5Tget_size(type);
    if (s.cls == H5T_INTEGER) s.is_unsigned = H5Tget_sign(type) == H5T_SGN_NONE;
    if (s.cls == H5T_STRING) {
        s.variable_string = H5Tis_variable_str(type) > 0;
        s.strpad = H5Tget_strpad(type);
    }
    s.dims.resize(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
    H5Sget_simple_extent_dims(space, s.dims.data(), nullptr);
    return s;
}

Shape attribute_shape(hid_t loc, const std::string& name) {
    INFO("attribute " << name);
    REQUIRE(H5Aexists(loc, name.c_str()) > 0);
    Closer a{H5Aopen(loc, name.c_str(), H5P_DEFAULT), H5Aclose};
    Closer t{H5Aget_type(a.id), H5Tclose};
    Closer s{H5Aget_space(a.id), H5Sclose};
    return shape_of(t.id, s.id);
}

std::vector<double> attribute_values(hid_t loc, const std::string& name) {
    Closer a{H5Aopen(loc, name.c_str(), H5P_DEFAULT), H5Aclose};
    Closer s{H5Aget_space(a.id), H5Sclose};
    std::vector<double> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s.id)));
    REQUIRE(H5Aread(a.id, H5T_NATIVE_DOUBLE, v.data()) >= 0);
    return v;
}

std::string attribute_string(hid_t loc, const std::string& name) {
    Closer a{H5Aopen(loc, name.c_str(), H5P_DEFAULT), H5Aclose};
    Closer t{H5Aget_type(a.id), H5Tclose};
    std::string s(H5Tget_size(t.id), '\0');
    REQUIRE(H5Aread(a.id, t.id, s.data()) >= 0);
    return s.substr(0, s.find('\0'));
}

void check_numeric(hid_t loc, const std::string& name, H5T_class_t cls, std::size_t size, bool is_unsigned,
                   std::vector<hsize_t> dims) {
    INFO("attribute " << name);
    const Shape s = attribute_shape(loc, name);
    CHECK(s.cls == cls);
    CHECK(s.size == size);
    if (cls == H5T_INTEGER) CHECK(s.is_unsigned == is_unsigned);
    CHECK(s.dims == dims);
}

void check_fixed_string(hid_t loc, const std::string& name) {
    INFO("attribute " << name);
    const Shape s = attribute_shape(loc, name);
    CHECK(s.cls == H5T_STRING);
    CHECK_FALSE(s.variable_string);
    CHECK(s.strpad == H5T_STR_NULLTERM);
    CHECK(s.dims.empty());
}

std::vector<std::string> dataset_names() {
    Particles<3> p;
    std::vector<std::string> names;
    for_each_field(p, false, [&](const FieldInfo& f, auto&) { names.emplace_back(f.name); });
    return names;
}

void check_group(hid_t file, const std::string& group, hsize_t rows, int compression) {
    Closer g{H5Gopen2(file, group.c_str(), H5P_DEFAULT), H5Gclose};
    REQUIRE(g.id >= 0);
    for (const auto& name : dataset_names()) {
        INFO(group << "/" << name);
        Closer d{H5Dopen2(g.id, name.c_str(), H5P_DEFAULT), H5Dclose};
        REQUIRE(d.id >= 0);
        Closer t{H5Dget_type(d.id), H5Tclose};
        Closer s{H5Dget_space(d.id), H5Sclose};
        const Shape shape = shape_of(t.id, s.id);
        const bool vector = name == "Coordinates" || name == "Velocities" || name == "Accelerations";
        CHECK(shape.dims == (vector ? std::vector<hsize_t>{rows, 3} : std::vector<hsize_t>{rows}));
        if (name == "ParticleIDs") {
            CHECK((shape.cls == H5T_INTEGER && shape.size == 8 && shape.is_unsigned));
        } else if (name == "MaterialIDs") {
            CHECK((shape.cls == H5T_INTEGER && shape.size == 4 && !shape.is_unsigned));
        } else {
            CHECK((shape.cls == H5T_FLOAT && shape.size == 8));
        }
        for (const auto& e : exponent_attribute_names) check_numeric(d.id, std::string(e), H5T_FLOAT, 4, false, {1});
        check_numeric(d.id, "a-scale exponent", H5T_FLOAT, 4, false, {1});
        check_numeric(d.id, "h-scale exponent", H5T_FLOAT, 4, false, {1});
        check_numeric(d.id, std::string(conversion_attribute_name), H5T_FLOAT, 8, false, {1});
        check_fixed_string(d.id, "Description");
        CHECK(attribute_values(d.id, "a-scale exponent") == std::vector<double>{0.0});
        CHECK(attribute_values(d.id, "h-scale exponent") == std::vector<double>{0.0});

        Closer dcpl{H5Dget_create_plist(d.id), H5Pclose};
        if (compression == 0) {
            CHECK(H5Pget_layout(dcpl.id) == H5D_CONTIGUOUS);
            CHECK(H5Pget_nfilters(dcpl.id) == 0);
        } else {
            REQUIRE(H5Pget_layout(dcpl.id) == H5D_CHUNKED);
            hsize_t chunk[2] = {0, 0};
            CHECK(H5Pget_chunk(dcpl.id, 2, chunk) == (vector ? 2 : 1));
            CHECK(chunk[0] == std::min<hsize_t>(rows, hsize_t{1} << 13));
            REQUIRE(H5Pget_nfilters(dcpl.id) == 2);
            unsigned flags = 0, level[1] = {0}, config = 0;
            std::size_t n = 1;
            CHECK(H5Pget_filter2(dcpl.id, 0, &flags, &n, level, 0, nullptr, &config) == H5Z_FILTER_SHUFFLE);
            n = 1;
            CHECK(H5Pget_filter2(dcpl.id, 1, &flags, &n, level, 0, nullptr, &config) == H5Z_FILTER_DEFLATE);
            CHECK(level[0] == static_cast<unsigned>(compression));
        }
    }
}

UnitExponents exponents_of(hid_t file, const std::string& dataset) {
    Closer d{H5Dopen2(file, dataset.c_str(), H5P_DEFAULT), H5Dclose};
    UnitExponents u;
    u.M = static_cast<float>(attribute_values(d.id, "U_M exponent").at(0));
    u.L = static_cast<float>(attribute_values(d.id, "U_L exponent").at(0));
    u.t = static_cast<float>(attribute_values(d.id, "U_t exponent").at(0));
    u.I = static_cast<float>(attribute_values(d.id, "U_I exponent").at(0));
    u.T = static_cast<float>(attribute_values(d.id, "U_T exponent").at(0));
    return u;
}

double conversion_of(hid_t file, const std::string& dataset) {
    Closer d{H5Dopen2(file, dataset.c_str(), H5P_DEFAULT), H5Dclose};
    return attribute_values(d.id, std::string(conversion_attribute_name)).at(0);
}

}  // namespace

TEST_CASE("snapshot layout: /Header attributes have the GADGET/SWIFT names, types and 1-D shapes", "[io][layout]") {
    ScratchDir dir;
    const SnapshotInfo info = test::sample_info(2);
    write_snapshot(dir / "s.hdf5", test::make_particles<2>(30, 6), info);
    Closer f{H5Fopen((dir / "s.hdf5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
    REQUIRE(f.id >= 0);
    Closer h{H5Gopen2(f.id, "Header", H5P_DEFAULT), H5Gclose};
    REQUIRE(h.id >= 0);

    check_numeric(h.id, "BoxSize", H5T_FLOAT, 8, false, {3});
    check_numeric(h.id, "Time", H5T_FLOAT, 8, false, {1});
    check_numeric(h.id, "Dimension", H5T_INTEGER, 4, false, {1});
    check_numeric(h.id, "NumPart_ThisFile", H5T_INTEGER, 8, false, {6});
    check_numeric(h.id, "NumPart_Total", H5T_INTEGER, 4, true, {6});
    check_numeric(h.id, "NumPart_Total_HighWord", H5T_INTEGER, 4, true, {6});
    check_numeric(h.id, "MassTable", H5T_FLOAT, 8, false, {6});
    check_numeric(h.id, "NumFilesPerSnapshot", H5T_INTEGER, 4, false, {1});
    check_numeric(h.id, "CanHaveTypes", H5T_INTEGER, 4, false, {6});
    check_numeric(h.id, "Redshift", H5T_FLOAT, 8, false, {1});
    check_numeric(h.id, "Scale-factor", H5T_FLOAT, 8, false, {1});
    check_numeric(h.id, "Periodic", H5T_INTEGER, 4, false, {3});
    check_numeric(h.id, "Step", H5T_INTEGER, 8, true, {1});
    check_numeric(h.id, "SnapshotIndex", H5T_INTEGER, 4, false, {1});
    for (const char* s : {"Code", "RunName", "OutputType", "MaterialNames"}) check_fixed_string(h.id, s);

    // In 2-D z takes the larger in-plane extent, so that yt's domain has no axis of zero width.
    CHECK(attribute_values(h.id, "BoxSize") == std::vector<double>{1.0, 2.0 / 3.0 - 0.1, 1.0});
    CHECK(attribute_values(h.id, "BoxLow") == std::vector<double>{-0.5, 0.1, 0.0});
    CHECK(attribute_values(h.id, "BoxHigh") == std::vector<double>{0.5, 2.0 / 3.0, 0.0});
    CHECK(attribute_values(h.id, "Time") == std::vector<double>{info.time});
    CHECK(attribute_values(h.id, "Dimension") == std::vector<double>{2});
    CHECK(attribute_values(h.id, "NumPart_ThisFile") == std::vector<double>{30, 0, 6, 0, 0, 0});
    CHECK(attribute_values(h.id, "NumPart_Total") == std::vector<double>{30, 0, 6, 0, 0, 0});
    CHECK(attribute_values(h.id, "NumPart_Total_HighWord") == std::vector<double>(6, 0.0));
    CHECK(attribute_values(h.id, "MassTable") == std::vector<double>(6, 0.0));
    CHECK(attribute_values(h.id, "NumFilesPerSnapshot") == std::vector<double>{1});
    CHECK(attribute_values(h.id, "CanHaveTypes") == std::vector<double>{1, 0, 1, 0, 0, 0});
    CHECK(attribute_values(h.id, "Redshift") == std::vector<double>{0});
    CHECK(attribute_values(h.id, "Scale-factor") == std::vector<double>{1});
    CHECK(attribute_values(h.id, "Periodic") == std::vector<double>{1, 0, 0});
    CHECK(attribute_string(h.id, "Code") == "SWIFT");  // yt's SWIFT frontend keys on it; /Code Code says disph
    CHECK(attribute_string(h.id, "RunName") == info.run_name);
    CHECK(attribute_string(h.id, "OutputType") == "FullVolume");
    CHECK(attribute_string(h.id, "MaterialNames") == "iron,silicate,wall");
}

TEST_CASE("snapshot layout: /Units, /Parameters and /Code carry cgs units, the spec and the version", "[io][layout]") {
    ScratchDir dir;
    const SnapshotInfo info = test::sample_info(3);
    write_snapshot(dir / "s.hdf5", test::make_particles<3>(5, 0), info);
    Closer f{H5Fopen((dir / "s.hdf5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};

    Closer units{H5Gopen2(f.id, "Units", H5P_DEFAULT), H5Gclose};
    REQUIRE(units.id >= 0);
    const std::vector<double> expected = {1000.0, 100.0, 1.0, 1.0, 1.0};
    for (std::size_t k = 0; k < unit_attribute_names.size(); ++k) {
        const std::string name(unit_attribute_names[k]);
        check_numeric(units.id, name, H5T_FLOAT, 8, false, {1});
        CHECK(attribute_values(units.id, name) == std::vector<double>{expected[k]});
    }
    CHECK(H5Aexists(units.id, "Unit mass in cgs (U_M)") > 0);

    Closer params{H5Gopen2(f.id, "Parameters", H5P_DEFAULT), H5Gclose};
    REQUIRE(params.id >= 0);
    check_fixed_string(params.id, "spec_json");
    CHECK(attribute_string(params.id, "spec_json") == info.parameters_json);

    Closer code{H5Gopen2(f.id, "Code", H5P_DEFAULT), H5Gclose};
    REQUIRE(code.id >= 0);
    check_fixed_string(code.id, "version");
    CHECK(attribute_string(code.id, "version") == info.code_version);
    check_fixed_string(code.id, "Code");
    CHECK(attribute_string(code.id, "Code") == "disph");
}

TEST_CASE("snapshot layout: the SWIFT run groups yt opens describe a non-cosmological run", "[io][layout]") {
    ScratchDir dir;
    SnapshotInfo info = test::sample_info(3);
    write_snapshot(dir / "mixed.hdf5", test::make_particles<3>(5, 0), info);
    info.periodic = {true, true, true};
    write_snapshot(dir / "periodic.hdf5", test::make_particles<3>(5, 0), info);
    for (const char* name : {"mixed.hdf5", "periodic.hdf5"}) {
        INFO(name);
        Closer f{H5Fopen((dir / name).c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
        REQUIRE(f.id >= 0);
        Closer runtime{H5Gopen2(f.id, "RuntimePars", H5P_DEFAULT), H5Gclose};
        REQUIRE(runtime.id >= 0);
        check_numeric(runtime.id, "PeriodicBoundariesOn", H5T_INTEGER, 4, false, {1});
        // SWIFT is periodic on every axis or on none: one axis with walls makes it none.
        CHECK(attribute_values(runtime.id, "PeriodicBoundariesOn") ==
              std::vector<double>{std::string(name) == "periodic.hdf5" ? 1.0 : 0.0});

        Closer policy{H5Gopen2(f.id, "Policy", H5P_DEFAULT), H5Gclose};
        REQUIRE(policy.id >= 0);
        check_numeric(policy.id, "cosmological integration", H5T_INTEGER, 4, false, {1});
        CHECK(attribute_values(policy.id, "cosmological integration") == std::vector<double>{0});
        Closer cosmology{H5Gopen2(f.id, "Cosmology", H5P_DEFAULT), H5Gclose};
        REQUIRE(cosmology.id >= 0);
        CHECK(attribute_values(cosmology.id, "Cosmological run") == std::vector<double>{0});

        Closer hydro{H5Gopen2(f.id, "HydroScheme", H5P_DEFAULT), H5Gclose};
        REQUIRE(hydro.id >= 0);
        check_fixed_string(hydro.id, "Scheme");
        CHECK(attribute_string(hydro.id, "Scheme") == "disph-smoothed");
        CHECK(attribute_values(hydro.id, "Dimension") == std::vector<double>{3});
        Closer subgrid{H5Gopen2(f.id, "SubgridScheme", H5P_DEFAULT), H5Gclose};
        CHECK(subgrid.id >= 0);

        Closer internal{H5Gopen2(f.id, "InternalCodeUnits", H5P_DEFAULT), H5Gclose};
        REQUIRE(internal.id >= 0);
        for (std::size_t k = 0; k < unit_attribute_names.size(); ++k)
            CHECK(attribute_values(internal.id, std::string(unit_attribute_names[k])) ==
                  std::vector<double>{unit_values_in_cgs[k]});
    }
}

TEST_CASE("snapshot layout: every dataset has unit exponents, conversion factor, description; chunked + deflate",
          "[io][layout]") {
    ScratchDir dir;
    write_snapshot(dir / "s.hdf5", test::make_particles<3>(40, 9), test::sample_info(3));
    Closer f{H5Fopen((dir / "s.hdf5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
    check_group(f.id, "PartType0", 40, 4);
    check_group(f.id, "PartType2", 9, 4);
}

TEST_CASE("snapshot layout: compression 0 gives contiguous datasets without filters; no walls, no PartType2",
          "[io][layout]") {
    ScratchDir dir;
    SnapshotInfo info = test::sample_info(2);
    info.compression = 0;
    write_snapshot(dir / "s.hdf5", test::make_particles<2>(12, 0), info);
    Closer f{H5Fopen((dir / "s.hdf5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
    check_group(f.id, "PartType0", 12, 0);
    CHECK(H5Lexists(f.id, "PartType2", H5P_DEFAULT) == 0);
    Closer h{H5Gopen2(f.id, "Header", H5P_DEFAULT), H5Gclose};
    CHECK(attribute_values(h.id, "CanHaveTypes") == std::vector<double>{1, 0, 0, 0, 0, 0});
}

TEST_CASE("snapshot layout: unit exponents and cgs factors of density, pressure, Y and velocity", "[io][layout]") {
    ScratchDir dir;
    write_snapshot(dir / "s.hdf5", test::make_particles<3>(3, 0), test::sample_info(3));
    Closer f{H5Fopen((dir / "s.hdf5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
    const auto rho = exponents_of(f.id, "PartType0/Density");
    CHECK((rho.M == 1 && rho.L == -3 && rho.t == 0 && rho.I == 0 && rho.T == 0));
    CHECK(conversion_of(f.id, "PartType0/Density") == Approx(1e-3));
    const auto P = exponents_of(f.id, "PartType0/Pressure");
    CHECK((P.M == 1 && P.L == -1 && P.t == -2));
    CHECK(conversion_of(f.id, "PartType0/Pressure") == Approx(10.0));
    CHECK(conversion_of(f.id, "PartType0/Y") == Approx(1e7));
    CHECK(conversion_of(f.id, "PartType0/Velocities") == Approx(100.0));
    CHECK(conversion_of(f.id, "PartType0/Masses") == Approx(1000.0));
    const auto T = exponents_of(f.id, "PartType0/Temperature");
    CHECK((T.T == 1 && T.M == 0));
    CHECK(conversion_of(f.id, "PartType0/SmoothedPressure") == Approx(10.0));
}

TEST_CASE("snapshot layout: under SSPH the smoothed quantity is stored with density units", "[io][layout]") {
    ScratchDir dir;
    SnapshotInfo info = test::sample_info(2);
    info.parameters_json = R"({"numerics":{"scheme":"ssph"}})";
    write_snapshot(dir / "s.hdf5", test::make_particles<2>(3, 0), info);
    Closer f{H5Fopen((dir / "s.hdf5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
    const auto u = exponents_of(f.id, "PartType0/SmoothedPressure");
    CHECK((u.M == 1 && u.L == -3 && u.t == 0));
}

TEST_CASE("snapshot layout: 2-D coordinates are stored as [N,3] with z = 0", "[io][layout]") {
    ScratchDir dir;
    const auto p = test::make_particles<2>(17, 4);
    write_snapshot(dir / "s.hdf5", p, test::sample_info(2));
    Closer f{H5Fopen((dir / "s.hdf5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
    for (const char* group : {"PartType0/Coordinates", "PartType2/Coordinates"}) {
        Closer d{H5Dopen2(f.id, group, H5P_DEFAULT), H5Dclose};
        Closer s{H5Dget_space(d.id), H5Sclose};
        std::vector<double> xyz(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s.id)));
        REQUIRE(H5Dread(d.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, xyz.data()) >= 0);
        const std::size_t offset = std::string(group) == "PartType0/Coordinates" ? 0 : 17;
        for (std::size_t i = 0; i < xyz.size() / 3; ++i) {
            CHECK(xyz[3 * i] == p.x[offset + i][0]);
            CHECK(xyz[3 * i + 2] == 0.0);
        }
    }
}
