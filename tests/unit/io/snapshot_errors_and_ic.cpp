// Reading foreign initial conditions, and the errors a bad file gives.
#include "io_test_support.hpp"

#include "disph/io/atomic_file.hpp"
#include "disph/io/hdf5_attributes.hpp"
#include "disph/io/hdf5_datasets.hpp"
#include "disph/io/snapshot.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <set>

using namespace disph;
using namespace disph::io;
using disph::io::test::ScratchDir;

namespace {

struct IcOptions {
    bool with_dimension = true;
    int dimension = 3;
    bool with_coordinates = true;
    bool with_masses = true;
    double mass_table_0 = 0.0;
    bool with_optional = false;
    bool nonzero_z = false;
    std::size_t coordinate_columns = 3;
    std::size_t n = 6;
};

// Writes a GADGET/SWIFT-style IC file the way other tools do: float32 positions, int32 ids, a scalar BoxSize,
// Code = "SWIFT", variable-length strings nowhere required.
void write_ic(const std::filesystem::path& file, const IcOptions& o) {
    const std::string w = file.string();
    h5::Handle f = h5::create_memory_file(w);
    {
        h5::Handle h = h5::create_group(f.get(), "Header", w);
        h5::write_attribute<double>(h.get(), "BoxSize", {2.5}, w);
        if (o.with_dimension) h5::write_attribute<std::int32_t>(h.get(), "Dimension", {o.dimension}, w);
        h5::write_attribute<std::uint32_t>(h.get(), "NumPart_ThisFile",
                                           {static_cast<std::uint32_t>(o.n), 0, 0, 0, 0, 0}, w);
        h5::write_attribute<double>(h.get(), "MassTable", {o.mass_table_0, 0, 0, 0, 0, 0}, w);
        h5::write_string_attribute(h.get(), "Code", "SWIFT", w);
    }
    h5::Handle g = h5::create_group(f.get(), "PartType0", w);
    const std::size_t n = o.n, cols = o.coordinate_columns;
    std::vector<double> xyz(n * cols), vel(n * 3), scalar(n);
    std::vector<std::int32_t> ids(n);
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t k = 0; k < cols; ++k)
            xyz[i * cols + k] = 0.25 * static_cast<double>(i) + static_cast<double>(k);
        if (cols == 3 && !o.nonzero_z) xyz[i * 3 + 2] = 0.0;
        for (std::size_t k = 0; k < 3; ++k) vel[i * 3 + k] = k == 2 ? 0.0 : -0.5 * static_cast<double>(i);
        scalar[i] = 1.0 + 0.5 * static_cast<double>(i);
        ids[i] = static_cast<std::int32_t>(100 + i);
    }
    const hid_t f32 = H5T_IEEE_F32LE, f64 = H5T_NATIVE_DOUBLE;
    if (o.with_coordinates) h5::write_rows(g.get(), "Coordinates", f32, f64, n, cols, xyz.data(), 4, w);
    h5::write_rows(g.get(), "Velocities", f32, f64, n, 3, vel.data(), 4, w);
    if (o.with_masses) h5::write_rows(g.get(), "Masses", f32, f64, n, 0, scalar.data(), 4, w);
    h5::write_rows(g.get(), "SmoothingLength", f32, f64, n, 0, scalar.data(), 4, w);
    h5::write_rows(g.get(), "ParticleIDs", H5T_STD_I32LE, H5T_NATIVE_INT32, n, 0, ids.data(), 4, w);
    if (o.with_optional) {
        h5::write_rows(g.get(), "Density", f64, f64, n, 0, scalar.data(), 0, w);
        h5::write_rows(g.get(), "InternalEnergy", f64, f64, n, 0, scalar.data(), 0, w);
        h5::write_rows(g.get(), "Temperature", f64, f64, n, 0, scalar.data(), 0, w);
        std::vector<std::int32_t> mat(n, 1);
        h5::write_rows(g.get(), "MaterialIDs", H5T_STD_U8LE, H5T_NATIVE_INT32, n, 0, mat.data(), 0, w);
    }
    const std::vector<char> image = h5::file_image(f.get(), w);
    io::write_text_atomically(file, std::string_view(image.data(), image.size()));
}

}  // namespace

TEST_CASE("initial conditions: a minimal SWIFT/GADGET file is read, the other fields are zero", "[io][ic]") {
    ScratchDir dir;
    write_ic(dir / "ic.hdf5", {});
    SnapshotInfo info;
    const auto p = read_snapshot<3>(dir / "ic.hdf5", &info);
    REQUIRE(p.size() == 6);
    CHECK(p.n_fluid == 6);
    CHECK(p.n_wall() == 0);
    CHECK(p.x[3][0] == 0.75);
    CHECK(p.x[3][1] == 1.75);
    CHECK(p.v[2][0] == -1.0);
    CHECK(p.m[4] == 3.0);
    CHECK(p.h[1] == 1.5);
    CHECK(p.id[5] == 105);
    for (std::size_t i = 0; i < p.size(); ++i) {
        CHECK(p.rho[i] == 0.0);
        CHECK(p.T[i] == 0.0);
        CHECK(p.Y[i] == 0.0);
        CHECK(p.material[i] == 0);
        CHECK(p.a[i][1] == 0.0);
    }
    CHECK(info.dimension == 3);
    CHECK(info.box_lo == std::array<double, 3>{0.0, 0.0, 0.0});
    CHECK(info.box_hi == std::array<double, 3>{2.5, 2.5, 2.5});
    CHECK(info.parameters_json.empty());
}

TEST_CASE("initial conditions: optional Density, InternalEnergy, Temperature, MaterialIDs are read", "[io][ic]") {
    ScratchDir dir;
    IcOptions o;
    o.with_optional = true;
    write_ic(dir / "ic.hdf5", o);
    const auto p = read_snapshot<3>(dir / "ic.hdf5");
    CHECK(p.rho[2] == 2.0);
    CHECK(p.u[2] == 2.0);
    CHECK(p.T[2] == 2.0);
    CHECK(p.material[2] == 1);
}

TEST_CASE("initial conditions: 2-D from [N,3] with z = 0, from [N,2], and without a Dimension attribute", "[io][ic]") {
    ScratchDir dir;
    IcOptions o;
    o.dimension = 2;
    write_ic(dir / "a.hdf5", o);
    CHECK(read_snapshot<2>(dir / "a.hdf5").x[2][1] == 1.5);

    o.coordinate_columns = 2;
    o.with_dimension = false;
    write_ic(dir / "b.hdf5", o);
    CHECK(read_snapshot<2>(dir / "b.hdf5").x[2][1] == 1.5);
    CHECK(read_snapshot_info(dir / "b.hdf5").dimension == 2);
}

TEST_CASE("initial conditions: MassTable[0] stands in for a missing Masses dataset", "[io][ic]") {
    ScratchDir dir;
    IcOptions o;
    o.with_masses = false;
    o.mass_table_0 = 0.125;
    write_ic(dir / "ic.hdf5", o);
    const auto p = read_snapshot<3>(dir / "ic.hdf5");
    for (double m : p.m) CHECK(m == 0.125);
}

TEST_CASE("read errors: a missing file is named", "[io][errors]") {
    ScratchDir dir;
    const auto file = dir / "nope.hdf5";
    REQUIRE_THROWS_AS(read_snapshot<3>(file), std::runtime_error);
    REQUIRE_THROWS_WITH(read_snapshot<3>(file), Catch::Contains(file.string()) && Catch::Contains("no such file"));
    REQUIRE_THROWS_WITH(read_snapshot_info(file), Catch::Contains(file.string()));
}

TEST_CASE("read errors: a file that is not HDF5 is named", "[io][errors]") {
    ScratchDir dir;
    std::ofstream(dir / "text.hdf5") << "not hdf5\n";
    REQUIRE_THROWS_WITH(read_snapshot<2>(dir / "text.hdf5"), Catch::Contains("text.hdf5") && Catch::Contains("HDF5"));
}

TEST_CASE("read errors: a file without Coordinates names the file and the dataset", "[io][errors]") {
    ScratchDir dir;
    IcOptions o;
    o.with_coordinates = false;
    write_ic(dir / "ic.hdf5", o);
    REQUIRE_THROWS_WITH(read_snapshot<3>(dir / "ic.hdf5"),
                        Catch::Contains((dir / "ic.hdf5").string() + ":/PartType0/Coordinates") &&
                            Catch::Contains("missing"));
}

TEST_CASE("read errors: a missing required dataset (Masses, no MassTable) is named", "[io][errors]") {
    ScratchDir dir;
    IcOptions o;
    o.with_masses = false;
    write_ic(dir / "ic.hdf5", o);
    REQUIRE_THROWS_WITH(read_snapshot<3>(dir / "ic.hdf5"),
                        Catch::Contains("/PartType0/Masses") && Catch::Contains("missing required dataset"));
}

TEST_CASE("read errors: a disph snapshot missing a restart field is refused", "[io][errors]") {
    ScratchDir dir;
    write_snapshot(dir / "s.hdf5", test::make_particles<2>(5, 0), test::sample_info(2));
    {
        h5::Handle f = h5::checked(H5Fopen((dir / "s.hdf5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, "s", "open");
        REQUIRE(H5Ldelete(f.get(), "PartType0/SmoothedPressure", H5P_DEFAULT) >= 0);
    }
    REQUIRE_THROWS_WITH(read_snapshot<2>(dir / "s.hdf5"), Catch::Contains("/PartType0/SmoothedPressure"));
}

TEST_CASE("read errors: a snapshot of the older layout (/Header Code \"disph\") is still read as disph's",
          "[io][errors]") {
    ScratchDir dir;
    write_snapshot(dir / "s.hdf5", test::make_particles<2>(5, 0), test::sample_info(2));
    {
        h5::Handle f = h5::checked(H5Fopen((dir / "s.hdf5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, "s", "open");
        REQUIRE(H5Adelete_by_name(f.get(), "Code", "Code", H5P_DEFAULT) >= 0);
        REQUIRE(H5Adelete_by_name(f.get(), "Header", "Code", H5P_DEFAULT) >= 0);
        h5::Handle header = h5::open_group(f.get(), "Header", "s");
        h5::write_string_attribute(header.get(), "Code", "disph", "s");
        REQUIRE(H5Ldelete(f.get(), "PartType0/SmoothedPressure", H5P_DEFAULT) >= 0);
    }
    REQUIRE_THROWS_WITH(read_snapshot<2>(dir / "s.hdf5"), Catch::Contains("/PartType0/SmoothedPressure"));
}

TEST_CASE("read errors: wrong dimension is refused with the file named", "[io][errors]") {
    ScratchDir dir;
    write_snapshot(dir / "s3.hdf5", test::make_particles<3>(4, 1), test::sample_info(3));
    REQUIRE_THROWS_WITH(read_snapshot<2>(dir / "s3.hdf5"),
                        Catch::Contains("s3.hdf5:/Header/Dimension") && Catch::Contains("3-D"));
    write_snapshot(dir / "s2.hdf5", test::make_particles<2>(4, 1), test::sample_info(2));
    REQUIRE_THROWS_WITH(read_snapshot<3>(dir / "s2.hdf5"), Catch::Contains("s2.hdf5:/Header/Dimension"));
}

TEST_CASE("read errors: non-zero z in a 2-D read of a file without Dimension", "[io][errors]") {
    ScratchDir dir;
    IcOptions o;
    o.with_dimension = false;
    o.nonzero_z = true;
    write_ic(dir / "ic.hdf5", o);
    REQUIRE_THROWS_WITH(read_snapshot<2>(dir / "ic.hdf5"),
                        Catch::Contains("/PartType0/Coordinates") && Catch::Contains("non-zero z"));
}

TEST_CASE("read errors: a dataset with the wrong number of rows is named with its shape", "[io][errors]") {
    ScratchDir dir;
    write_ic(dir / "ic.hdf5", {});
    {
        h5::Handle f =
            h5::checked(H5Fopen((dir / "ic.hdf5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, "ic", "open");
        REQUIRE(H5Ldelete(f.get(), "PartType0/SmoothingLength", H5P_DEFAULT) >= 0);
        const std::vector<double> h(4, 1.0);
        h5::write_rows(f.get(), "PartType0/SmoothingLength", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 4, 0, h.data(), 0,
                       "ic");
    }
    REQUIRE_THROWS_WITH(read_snapshot<3>(dir / "ic.hdf5"),
                        Catch::Contains("/PartType0/SmoothingLength") && Catch::Contains("[4]") &&
                            Catch::Contains("expected [6]"));
}

TEST_CASE("HDF5 errors are not printed to stderr and become exceptions", "[io][errors]") {
    ScratchDir dir;
    write_snapshot(dir / "s.hdf5", test::make_particles<2>(2, 0), test::sample_info(2));
    h5::silence_hdf5_errors();
    h5::Handle f = h5::open_file_read_only(dir / "s.hdf5");
    REQUIRE_THROWS_WITH(h5::checked(H5Gopen2(f.get(), "NoSuchGroup", H5P_DEFAULT), H5Gclose, "where", "cannot open"),
                        Catch::StartsWith("where: cannot open"));
    CHECK(h5::last_hdf5_error().empty());
}
