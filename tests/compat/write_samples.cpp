// Writes sample output directories for check_snapshot.py: 2d/ and 3d/ (two snapshots each, their .xmf and
// snapshots.xmf, as disph-run lays them out), broken/ and broken-for-yt/ (2-D samples with faults the checker
// must find).
#include "disph/io/hdf5_attributes.hpp"
#include "disph/io/snapshot.hpp"

#include <hdf5.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace disph;

namespace {

template <int Dim>
struct Lattice {
    static constexpr int nx = Dim == 2 ? 16 : 8, ny = 12, nz = Dim == 2 ? 1 : 6, wall_layers = 2;
    static constexpr double dx = 1.0 / nx;
};

// A Rayleigh–Taylor-like column: iron (material 0) above silicate (1) on wall layers (material -1, as the engine).
template <int Dim>
Particles<Dim> sample_particles(double time) {
    using L = Lattice<Dim>;
    const int nx = L::nx, ny = L::ny, nz = L::nz, wall_layers = L::wall_layers;
    const double dx = L::dx;
    std::vector<Vec<Dim>> fluid, wall;
    for (int k = 0; k < nz; ++k)
        for (int j = -wall_layers; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                Vec<Dim> x;
                x[0] = (i + 0.5) * dx;
                x[1] = (j + 0.5) * dx;
                if constexpr (Dim == 3) x[2] = (k + 0.5) * dx;
                (j < 0 ? wall : fluid).push_back(x);
            }
    Particles<Dim> p;
    p.resize(fluid.size() + wall.size());
    p.n_fluid = fluid.size();
    for (std::size_t i = 0; i < p.size(); ++i) {
        p.x[i] = i < p.n_fluid ? fluid[i] : wall[i - p.n_fluid];
        const bool is_wall = p.is_wall(i);
        const double height = p.x[i][1];
        const bool iron = !is_wall && height > 0.5 * ny * dx;
        p.material[i] = is_wall ? -1 : (iron ? 0 : 1);
        p.rho[i] = iron ? 7000.0 : 3000.0;
        p.m[i] = p.rho[i] * std::pow(dx, Dim);
        p.h[i] = 1.3 * dx;
        p.T[i] = 2000.0 + 10.0 * height;
        p.c_V[i] = iron ? 450.0 : 1200.0;
        p.u[i] = p.c_V[i] * p.T[i];
        p.P[i] = 1e5 + p.rho[i] * 9.81 * (ny * dx - height);
        p.pbar[i] = p.P[i];
        p.Y[i] = p.P[i] * p.m[i] / p.rho[i];
        p.cs[i] = iron ? 4000.0 : 6000.0;
        p.gamma_th[i] = 1.5;
        p.vsig[i] = 2.0 * p.cs[i];
        p.a[i][1] = is_wall ? 0.0 : -9.81;
        if (!is_wall) {
            p.v[i][1] = -9.81 * time * (iron ? 1.0 : -1.0) * 1e-3;
            p.x[i][1] += 0.5 * p.v[i][1] * time;
        }
        p.id[i] = 1000 + i;
    }
    return p;
}

template <int Dim>
void write_run(const fs::path& dir) {
    fs::create_directories(dir);
    const nlohmann::json spec = {
        {"name", "compat-sample"},
        {"dimension", Dim},
        {"numerics", {{"scheme", "disph-smoothed"}, {"wall_correction", true}}},
        {"output", {{"times", {0.0, 0.25}}, {"compression", 4}}},
        {"stop", {{"time", 0.25}}}};
    std::vector<fs::path> files;
    int index = 0;
    for (const double time : {0.0, 0.25}) {
        io::SnapshotInfo info;
        info.time = time;
        info.step = static_cast<std::uint64_t>(100 * index);
        info.index = index;
        info.dimension = Dim;
        info.run_name = "compat-sample-" + std::to_string(Dim) + "d";
        info.parameters_json = spec.dump();
        info.material_names = {"iron", "silicate"};
        using L = Lattice<Dim>;
        info.box_lo = {0.0, -L::wall_layers * L::dx, 0.0};
        info.box_hi = {1.0, L::ny * L::dx, Dim == 3 ? L::nz * L::dx : 0.0};
        info.periodic = {true, false, Dim == 3};
        info.compression = index == 0 ? 4 : 0;  // both settings must satisfy the checker
        files.push_back(dir / io::snapshot_file_name(index));
        io::write_snapshot(files.back(), sample_particles<Dim>(time), info);
        io::write_xdmf(files.back());
        ++index;
    }
    io::write_xdmf_series(dir / "snapshots.xmf", files);
}

// Faults: a dataset without its "U_L exponent", and an .xmf DataItem naming a dataset that does not exist.
void write_broken(const fs::path& dir) {
    write_run<2>(dir);
    const fs::path snapshot = dir / io::snapshot_file_name(1);
    const hid_t f = H5Fopen(snapshot.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t d = f >= 0 ? H5Dopen2(f, "PartType0/Density", H5P_DEFAULT) : -1;
    const bool removed = d >= 0 && H5Adelete(d, "U_L exponent") >= 0;
    if (d >= 0) H5Dclose(d);
    if (f >= 0) H5Fclose(f);
    if (!removed) throw std::runtime_error(snapshot.string() + ": cannot remove an attribute");

    const fs::path xmf = dir / "snapshot_0000.xmf";
    std::stringstream text;
    text << std::ifstream(xmf).rdbuf();
    std::string s = text.str();
    const std::string from = ":/PartType0/Temperature<", to = ":/PartType0/NoSuchDataset<";
    const auto pos = s.find(from);
    if (pos == std::string::npos) throw std::runtime_error(xmf.string() + ": no Temperature DataItem");
    s.replace(pos, from.size(), to);
    std::ofstream(xmf, std::ios::trunc) << s;
}

// Faults yt stumbles on: /Header Code as snapshots had it before ("disph": yt then tries its GADGET frontend),
// and no /RuntimePars (a KeyError in yt's SWIFT frontend).
void write_broken_for_yt(const fs::path& dir) {
    write_run<2>(dir);
    const fs::path snapshot = dir / io::snapshot_file_name(0);
    const hid_t f = H5Fopen(snapshot.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t header = f >= 0 ? H5Gopen2(f, "Header", H5P_DEFAULT) : -1;
    bool changed = header >= 0 && H5Adelete(header, "Code") >= 0;
    if (changed) io::h5::write_string_attribute(header, "Code", "disph", snapshot.string());
    changed = changed && H5Ldelete(f, "RuntimePars", H5P_DEFAULT) >= 0;
    if (header >= 0) H5Gclose(header);
    if (f >= 0) H5Fclose(f);
    if (!changed) throw std::runtime_error(snapshot.string() + ": cannot change /Header Code or remove /RuntimePars");
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: compat_write_samples OUTDIR\n";
        return 2;
    }
    try {
        const fs::path out = argv[1];
        fs::remove_all(out);
        write_run<2>(out / "2d");
        write_run<3>(out / "3d");
        write_broken(out / "broken");
        write_broken_for_yt(out / "broken-for-yt");
        std::cout << "samples written to " << out.string() << "\n";
    } catch (const std::exception& e) {
        std::cerr << "compat_write_samples: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
