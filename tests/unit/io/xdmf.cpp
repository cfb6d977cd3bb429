#include "io_test_support.hpp"

#include "disph/io/snapshot.hpp"
#include "disph/io/snapshot_fields.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

using namespace disph;
using namespace disph::io;
using disph::io::test::ScratchDir;

namespace {

std::string slurp(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) ++n;
    return n;
}

std::vector<std::string> time_values(const std::string& xml) {
    std::vector<std::string> values;
    const std::string open = "<Time Value=\"";
    for (auto pos = xml.find(open); pos != std::string::npos; pos = xml.find(open, pos + 1)) {
        const auto first = pos + open.size(), last = xml.find('"', first);
        if (last == std::string::npos) break;
        values.push_back(xml.substr(first, last - first));
    }
    return values;
}

}  // namespace

TEST_CASE("xdmf: snapshot_NNNN.xmf lists every dataset of both groups with relative paths", "[io][xdmf]") {
    ScratchDir dir;
    const auto file = dir / snapshot_file_name(3);
    SnapshotInfo info = test::sample_info(3);
    write_snapshot(file, test::make_particles<3>(21, 5), info);
    write_xdmf(file);

    const auto xmf = dir / "snapshot_0003.xmf";
    REQUIRE(std::filesystem::exists(xmf));
    CHECK_FALSE(std::filesystem::exists(dir / "snapshot_0003.xmf.tmp"));
    const std::string xml = slurp(xmf);

    CHECK(xml.find(dir.path().string()) == std::string::npos);
    CHECK(count(xml, "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"21\"/>") == 1);
    CHECK(count(xml, "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"5\"/>") == 1);
    CHECK(count(xml, "<Geometry GeometryType=\"XYZ\">") == 2);
    CHECK(count(xml, "<DataItem Dimensions=\"21 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
                     "snapshot_0003.hdf5:/PartType0/Coordinates</DataItem>") == 1);
    CHECK(count(xml, "snapshot_0003.hdf5:/PartType2/Coordinates</DataItem>") == 1);

    Particles<3> p;
    std::size_t fields_seen = 0;
    for_each_field(p, false, [&](const FieldInfo& f, auto&) {
        const std::string name(f.name);
        if (name == "Coordinates") return;
        ++fields_seen;
        INFO(name);
        CHECK(count(xml, "<Attribute Name=\"" + name + "\"") == 2);
        CHECK(count(xml, ":/PartType0/" + name + "</DataItem>") == 1);
        CHECK(count(xml, ":/PartType2/" + name + "</DataItem>") == 1);
    });
    CHECK(count(xml, "Center=\"Node\"") == 2 * fields_seen);
    CHECK(count(xml, "<Attribute Name=\"Velocities\" AttributeType=\"Vector\" Center=\"Node\">") == 2);
    CHECK(count(xml, "<Attribute Name=\"Density\" AttributeType=\"Scalar\" Center=\"Node\">") == 2);
    CHECK(count(xml, "<DataItem Dimensions=\"21\" NumberType=\"UInt\" Precision=\"8\" Format=\"HDF\">"
                     "snapshot_0003.hdf5:/PartType0/ParticleIDs<") == 1);
    CHECK(count(xml, "<DataItem Dimensions=\"5\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">"
                     "snapshot_0003.hdf5:/PartType2/MaterialIDs<") == 1);
    CHECK(count(xml, "<DataItem Dimensions=\"21 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
                     "snapshot_0003.hdf5:/PartType0/Velocities<") == 1);

    const auto times = time_values(xml);
    REQUIRE(times.size() == 1);
    CHECK(std::stod(times[0]) == info.time);
}

TEST_CASE("xdmf: a snapshot without walls has a single grid", "[io][xdmf]") {
    ScratchDir dir;
    const auto file = dir / snapshot_file_name(0);
    write_snapshot(file, test::make_particles<2>(9, 0), test::sample_info(2));
    write_xdmf(file);
    const std::string xml = slurp(dir / "snapshot_0000.xmf");
    CHECK(count(xml, "GridType=\"Uniform\"") == 1);
    CHECK(xml.find("PartType2") == std::string::npos);
}

TEST_CASE("xdmf: the series is a temporal collection with exact times and paths relative to it", "[io][xdmf]") {
    ScratchDir dir;
    std::filesystem::create_directories(dir / "out");
    std::vector<std::filesystem::path> files;
    std::vector<double> times;
    for (int k = 0; k < 3; ++k) {
        SnapshotInfo info = test::sample_info(2);
        info.index = k;
        info.time = 0.1 * k + 1e-17 * k;
        times.push_back(info.time);
        files.push_back(dir / "out" / snapshot_file_name(k));
        write_snapshot(files.back(), test::make_particles<2>(10 + static_cast<std::size_t>(k), 2), info);
    }

    write_xdmf_series(dir / "out" / "snapshots.xmf", files);
    const std::string beside = slurp(dir / "out" / "snapshots.xmf");
    CHECK(count(beside, "CollectionType=\"Temporal\"") == 1);
    CHECK(count(beside, "CollectionType=\"Spatial\"") == 3);
    CHECK(count(beside, ">snapshot_0001.hdf5:/PartType0/Coordinates<") == 1);
    CHECK(count(beside, ">snapshot_0002.hdf5:/PartType2/Coordinates<") == 1);
    CHECK(count(beside, "NumberOfElements=\"12\"") == 1);
    const auto parsed = time_values(beside);
    REQUIRE(parsed.size() == 3);
    for (std::size_t k = 0; k < 3; ++k) CHECK(std::stod(parsed[k]) == times[k]);
    CHECK_FALSE(std::filesystem::exists(dir / "out" / "snapshots.xmf.tmp"));

    write_xdmf_series(dir / "all.xmf", files);
    const std::string above = slurp(dir / "all.xmf");
    CHECK(count(above, ">out/snapshot_0000.hdf5:/PartType0/Coordinates<") == 1);
    CHECK(above.find(dir.path().string()) == std::string::npos);
}

TEST_CASE("xdmf: a missing snapshot is an error naming it, and no series file is left", "[io][xdmf]") {
    ScratchDir dir;
    REQUIRE_THROWS_WITH(write_xdmf(dir / "snapshot_0009.hdf5"), Catch::Contains("snapshot_0009.hdf5"));
    REQUIRE_THROWS_WITH(write_xdmf_series(dir / "snapshots.xmf", {dir / "snapshot_0009.hdf5"}),
                        Catch::Contains("snapshot_0009.hdf5"));
    CHECK_FALSE(std::filesystem::exists(dir / "snapshots.xmf"));
    CHECK_FALSE(std::filesystem::exists(dir / "snapshots.xmf.tmp"));
}
