// Throughput of the time-stepping loop on a periodic 3-D box of liquid iron (bench/README.md).
#include "disph/kernels/kernel.hpp"
#include "disph/neighbors/neighbor_list.hpp"
#include "disph/parallel/wait_policy.hpp"
#include "disph/scenario/builder.hpp"
#include "disph/scenario/scenario.hpp"
#include "disph/sim/simulation.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/resource.h>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace {

using Clock = std::chrono::steady_clock;

struct Case {
    std::string scheme = "disph-smoothed";
    std::string kernel = "wendland-c2";
    double h_factor = 1.44;
    int n_side = 32;
    double spacing = 50.0;      // [m]
    double velocity = 0.0;      // amplitude of an optional shear + compression flow [m/s]
    bool viscosity = true;      // artificial viscosity
    std::string smoothing_length;  // adaptive or fixed; empty: the engine's default
    double skin = -1.0;            // largest Verlet skin; < 0: the engine's default
};

// 40 GPa, 3500 K liquid iron (rho = 8377 kg/m^3, c_s = 5765 m/s), periodic on every axis, no walls.
nlohmann::json box_spec(const Case& c) {
    const double L = c.spacing * c.n_side;
    nlohmann::json region = {{"material", "iron"},
                             {"shape", {{"type", "box"}, {"min", {0, 0, 0}}, {"max", {L, L, L}}}},
                             {"spacing", c.spacing},
                             {"lattice", "cubic"},
                             {"pressure", 4e10},
                             {"temperature", 3500}};
    if (c.velocity > 0.0) {
        std::ostringstream a, b, w;
        a.precision(17);
        a << c.velocity << "*sin(2*pi*y/" << L << ")";
        b << 0.4 * c.velocity << "*sin(2*pi*z/" << L << ")*cos(2*pi*x/" << L << ")";
        w << 0.2 * c.velocity << "*sin(2*pi*z/" << L << ")";
        region["velocity"] = {a.str(), b.str(), w.str()};
    }
    nlohmann::json numerics = {{"scheme", c.scheme}, {"kernel", c.kernel}, {"h_factor", c.h_factor}};
    if (!c.smoothing_length.empty()) numerics["smoothing_length"] = c.smoothing_length;
    if (c.skin >= 0.0) numerics["neighbor_skin"] = c.skin;
    return {{"name", "throughput-box"},
            {"dimension", 3},
            {"domain", {{"min", {0, 0, 0}}, {"max", {L, L, L}}}},
            {"materials", {{{"name", "iron"}, {"eos", {{"type", "kuwayama-iron"}}}}}},
            {"regions", {region}},
            {"boundaries", {{"x", "periodic"}, {"y", "periodic"}, {"z", "periodic"}}},
            {"physics",
             {{"gravity", {0, 0, 0}},
              {"artificial_viscosity", {{"enabled", c.viscosity}, {"alpha", 1.0}, {"beta", 2.0}, {"balsara", true}}},
              {"isothermal", true}}},
            {"numerics", numerics},
            {"stop", {{"steps", 1000000}}}};
}

// Mean number of neighbours j != i with |x_i - x_j| < 2 h_i, from the positions (no Verlet skin).
double mean_neighbors_in_support(const disph::Simulation<3>& sim) {
    const auto& p = sim.particles();
    disph::NeighborList<3> nl;
    nl.build(sim.box(), p.x, p.h, p.n_fluid, disph::kernels::WendlandC2<3>::support_factor);
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < p.n_fluid; ++i) {
        const double H2 = 4.0 * p.h[i] * p.h[i];
        for (const disph::Index j : nl.of(i)) pairs += norm2(sim.box().separation(p.x[i], p.x[j])) < H2;
    }
    return static_cast<double>(pairs) / static_cast<double>(p.n_fluid);
}

// FNV-1a over the bytes of the evolved fields, to check that a change leaves results bitwise identical.
std::uint64_t digest(const disph::Particles<3>& p) {
    std::uint64_t hash = 1469598103934665603ull;
    auto add = [&](const void* data, std::size_t bytes) {
        const auto* b = static_cast<const unsigned char*>(data);
        for (std::size_t k = 0; k < bytes; ++k) hash = (hash ^ b[k]) * 1099511628211ull;
    };
    add(p.x.data(), p.x.size() * sizeof(p.x[0]));
    add(p.v.data(), p.v.size() * sizeof(p.v[0]));
    for (const auto* f : {&p.T, &p.rho, &p.P, &p.Y, &p.h}) add(f->data(), f->size() * sizeof(double));
    return hash;
}

// One line per component, "memory <bytes per particle> <component>", then the total.
void print_memory_usage(const disph::MemoryUsage& usage, std::size_t n) {
    std::size_t total = 0;
    for (const auto& item : usage) {
        std::printf("memory %8.1f %s\n", static_cast<double>(item.bytes) / static_cast<double>(n), item.component.c_str());
        total += item.bytes;
    }
    std::printf("memory %8.1f total\n", static_cast<double>(total) / static_cast<double>(n));
}

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double cpu_seconds() {
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    return static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

// Peak resident set of this process [bytes] (VmHWM, else ru_maxrss).
double peak_rss_bytes() {
    std::ifstream in("/proc/self/status");
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("VmHWM:", 0) == 0) return 1024.0 * std::stod(line.substr(6));
    }
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    return 1024.0 * static_cast<double>(ru.ru_maxrss);
}

double load_average() {
    double l = 0.0;
    std::ifstream("/proc/loadavg") >> l;
    return l;
}

}  // namespace

int main(int argc, char** argv) {
    disph::parallel::reexec_with_passive_wait(argv);
    Case c;
    std::vector<int> threads{1};
    int steps = 0;
    int repeats = 3;
    bool header = false;
    bool show_digest = false;
    bool best = false;
    bool memory = false;
    CLI::App app{"disph throughput: particle updates per second of the stepping loop, one line per thread count"};
    app.add_option("--scheme", c.scheme, "ssph, disph-iterative, disph-smoothed, disph-raw")->capture_default_str();
    app.add_option("--kernel", c.kernel, "cubic-spline, wendland-c2, wendland-c4, wendland-c6")->capture_default_str();
    app.add_option("--h-factor", c.h_factor, "h = h_factor * spacing")->capture_default_str();
    app.add_option("--n-side", c.n_side, "particles per axis; N = n_side^3")->capture_default_str();
    app.add_option("--threads", threads, "OpenMP thread counts, one line each")->delimiter(',')->capture_default_str();
    app.add_option("--steps", steps, "timed steps per repeat (0: about 2e6 particle updates)")->capture_default_str();
    app.add_option("--repeats", repeats, "timed repeats; the median is reported")->capture_default_str()->check(CLI::PositiveNumber);
    app.add_option("--velocity", c.velocity, "amplitude of a smooth shear + compression flow [m/s] (0: at rest)")->capture_default_str();
    app.add_option("--smoothing-length", c.smoothing_length, "adaptive or fixed (default: the engine's)");
    app.add_option("--skin", c.skin, "largest Verlet skin of the neighbour lists (default: the engine's)");
    app.add_flag("--no-viscosity{false}", c.viscosity, "switch artificial viscosity off");
    app.add_flag("--best", best, "report the fastest repeat instead of the median (for A/B comparisons on a busy machine)");
    app.add_flag("--digest", show_digest, "append a hash of the final particle state (x, v, T, rho, P, Y, h)");
    app.add_flag("--memory", memory, "append the heap bytes per particle held by each component after the run");
    app.add_flag("--header", header, "print the column names first");
    CLI11_PARSE(app, argc, argv);

    const disph::Scenario sc = disph::parse_scenario(box_spec(c));
    const std::size_t n = static_cast<std::size_t>(c.n_side) * c.n_side * c.n_side;
    if (steps <= 0) steps = std::max(3, static_cast<int>(std::lround(2e6 / static_cast<double>(n))));

    if (header)
        std::printf("%-15s %-13s %5s %7s %3s %6s %5s %8s %12s %12s %12s %9s %8s %6s %5s\n", "scheme", "kernel", "h_fac",
                    "N", "thr", "ngb", "steps", "wall_s", "updates/s", "per_core", "per_cpu_s", "rss_B/p", "list_s", "cpu%", "load");
    for (const int nt : threads) {
#ifdef _OPENMP
        omp_set_num_threads(nt);
#endif
        disph::Simulation<3> sim(sc, disph::build_fluid<3>(sc, disph::make_materials(sc)));
        sim.advance(sim.next_timestep(1e30, disph::Limiter::stop));  // warm-up
        const double load = load_average();
        std::vector<double> wall(static_cast<std::size_t>(repeats)), cpu(wall.size());
        for (std::size_t r = 0; r < wall.size(); ++r) {
            const double c0 = cpu_seconds();
            const auto t0 = Clock::now();
            for (int s = 0; s < steps; ++s) sim.advance(sim.next_timestep(1e30, disph::Limiter::stop));
            wall[r] = seconds_since(t0);
            cpu[r] = cpu_seconds() - c0;
        }
        const double rss = peak_rss_bytes();  // before the extra lists below
        const double ngb = mean_neighbors_in_support(sim);
        // A rebuild of the list the stepping uses (with its skin); the first build also pays page faults.
        disph::NeighborList<3> nl;
        const auto& p = sim.particles();
        const double list_scale = disph::kernels::WendlandC2<3>::support_factor * (1.0 + sim.neighbor_skin());
        nl.build(sim.box(), p.x, p.h, p.n_fluid, list_scale);
        const auto t_list = Clock::now();
        nl.build(sim.box(), p.x, p.h, p.n_fluid, list_scale);
        const double list_s = seconds_since(t_list);
        std::vector<std::size_t> order(wall.size());
        for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
        std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return wall[a] < wall[b]; });
        const std::size_t med = best ? order.front() : order[order.size() / 2];
        const double updates = static_cast<double>(n) * steps / wall[med];
        std::printf("%-15s %-13s %5.2f %7zu %3d %6.1f %5d %8.3f %12.4g %12.4g %12.4g %9.0f %8.3f %6.0f %5.2f\n",
                    c.scheme.c_str(), c.kernel.c_str(), c.h_factor, n, nt, ngb, steps, wall[med], updates,
                    updates / nt, static_cast<double>(n) * steps / cpu[med], rss / static_cast<double>(n), list_s,
                    100.0 * cpu[med] / (wall[med] * nt), load);
        if (show_digest) std::printf("digest %016llx\n", static_cast<unsigned long long>(digest(sim.particles())));
        if (memory) print_memory_usage(sim.memory_usage(), n);
        std::fflush(stdout);
    }
    return 0;
}
