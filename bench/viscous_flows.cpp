// Resolution sweep of the transport verification (Poiseuille, Couette, slab conduction), the explicit vs
// variable-inertia comparison at η = 1e19 Pa s, and the time-step limits at planetary scale.
// Writes docs/verification-viscous.csv and docs/verification-viscous.md (see bench/README.md).
#include "support/scenario_runs.hpp"
#include "support/viscous_flows.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

using namespace disph;

namespace {

struct Row {
    std::string the_case;
    int n;
    test::ProfileError e;
};

std::string fmt(double v, int digits = 3) {
    std::ostringstream os;
    os << std::setprecision(digits) << v;
    return os.str();
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Viscous-flow and conduction verification sweep"};
    std::string out_dir = std::string(DISPH_SOURCE_DIR) + "/docs";
    int n_max = 80;
    app.add_option("--out", out_dir, "directory for verification-viscous.{csv,md}");
    app.add_option("--n-max", n_max, "finest resolution (particles across)");
    CLI11_PARSE(app, argc, argv);

    std::vector<Row> rows;
    for (int n = 10; n <= n_max; n *= 2) {
        rows.push_back({"poiseuille", n, test::channel_error(test::Flow::poiseuille, n)});
        rows.push_back({"couette", n, test::channel_error(test::Flow::couette, n)});
        rows.push_back({"slab-conduction", n, test::slab_error(n)});
        std::cerr << "n = " << n << " done\n";
    }
    // Ablations up to n = 40: the plain Brookshaw sums (no second-moment normalisation), and the numerics before
    // today's defaults (docs/physics.md, "Default numerics"; the scenes already ask for the square lattice).
    const std::vector<std::pair<std::string, std::vector<std::string>>> ablations = {
        {" (plain sums)", {"/numerics/laplacian_normalisation=false"}},
        {" (old numerics)",
         {"/numerics/shifting=false", "/numerics/gradient_correction=false", "/numerics/pressure_force=\"absolute\"",
          "/numerics/wall_clearance=0", "/numerics/density_diffusion=0"}}};
    for (const auto& [suffix, sets] : ablations)
        for (int n = 10; n <= std::min(n_max, 40); n *= 2) {
            rows.push_back({"poiseuille" + suffix, n, test::channel_error(test::Flow::poiseuille, n, sets)});
            rows.push_back({"couette" + suffix, n, test::channel_error(test::Flow::couette, n, sets)});
            rows.push_back({"slab-conduction" + suffix, n, test::slab_error(n, sets)});
        }

    // η = 1e19 Pa s Couette across 100 km (test::mantle_couette_setup), n = 20.
    const test::ChannelSetup mantle = test::mantle_couette_setup();
    struct VimRow { double xi; test::ProfileError e; };
    std::vector<VimRow> vim;
    for (const double xi : {1.0, 1e14, 1e17}) {
        std::ostringstream o;
        o << "/numerics/inertia_factor=" << std::setprecision(17) << xi;
        vim.push_back({xi, test::channel_error(test::Flow::couette, 20, {o.str()}, mantle)});
    }

    // Time-step limits for liquid iron at 40 GPa, 3500 K (Kuwayama EOS) with the method's transport values.
    struct DtRow { double dx, dt; std::string limiter; };
    std::vector<DtRow> dts;
    for (const double dx : {500.0, 1000.0, 2000.0, 5000.0, 10000.0}) {
        const double L = 20 * dx;
        std::ostringstream dom;
        dom << "[" << L << "," << L << "]";
        const Scenario sc = test::scenario_from(
            test::load_example("uniform-pressure-2d.json"),
            {"/domain/max=" + dom.str(), "/regions/0/shape/max=" + dom.str(), "/regions/0/spacing=" + fmt(dx, 10),
             R"(/materials/0={"name":"iron","eos":{"type":"kuwayama-iron"},"c_V":1000,"viscosity":1e11,"conductivity":1e13})",
             "/physics/viscosity=true", "/physics/conduction=true", "/physics/isothermal=false"});
        Simulation<2> sim(sc, build_fluid<2>(sc, make_materials(sc)));
        const TimeStep ts = sim.next_timestep(1e30, Limiter::stop);
        dts.push_back({dx, ts.dt, to_string(ts.limiter)});
    }

    std::ofstream csv(out_dir + "/verification-viscous.csv");
    csv << "case,n,rms_error,steps,seconds\n" << std::setprecision(6);
    for (const auto& r : rows) csv << '"' << r.the_case << "\"," << r.n << ',' << r.e.rms << ',' << r.e.steps << ',' << r.e.seconds << '\n';
    for (const auto& v : vim)
        csv << "couette-eta1e19-xi" << v.xi << ",20," << v.e.rms << ',' << v.e.steps << ',' << v.e.seconds << '\n';

    std::ofstream md(out_dir + "/verification-viscous.md");
    md << "# Viscous flow and heat conduction: verification\n\n"
       << "Written by `build/bench/disph-viscous-flows` (bench/viscous_flows.cpp); numbers below are from that run.\n"
       << "Scenes and analytic answers: tests/support/viscous_flows.hpp (docs/numerics-notes.md §4.5, §4.6). 2-D, Wendland C2,\n"
       << "h = 1.3 Δx, disph-smoothed, no artificial viscosity, Tait liquid on the square lattice the scenes ask for, the\n"
       << "default numerics otherwise (docs/physics.md, \"Default numerics\": gradient correction, shifting, density\n"
       << "diffusion and, in the channels, which the fluid fills and closes, the relative pressure force); \"old\n"
       << "numerics\" rows switch those off (absolute force, wall clearance 0). n particles across the channel/slab,\n"
       << "8 along the periodic direction. Error: RMS over particles of (numerical − series)/scale, the largest of\n"
       << "the three sample times (channel: t = 0.1, 0.3, 1 L²/ν, scale v_max; slab: κt/L² = 0.02, 0.05, 0.1,\n"
       << "scale T0 − Tb). Order: log2 of the error ratio between successive resolutions.\n\n"
       << "| case | n | RMS error | order | steps | wall time [s] |\n|---|---|---|---|---|---|\n";
    for (const char* c : {"poiseuille", "couette", "slab-conduction", "poiseuille (plain sums)", "couette (plain sums)",
                          "slab-conduction (plain sums)", "poiseuille (old numerics)", "couette (old numerics)",
                          "slab-conduction (old numerics)"}) {
        double prev = 0.0;
        for (const auto& r : rows) {
            if (r.the_case != c) continue;
            md << "| " << c << " | " << r.n << " | " << fmt(r.e.rms) << " | "
               << (prev > 0 ? fmt(std::log2(prev / r.e.rms), 2) : std::string("–")) << " | " << r.e.steps << " | "
               << fmt(r.e.seconds, 2) << " |\n";
            prev = r.e.rms;
        }
    }
    md << "\n## What the CTests check (tests/verification/viscous_flows.cpp)\n\n"
       << "Each of the three cases runs n = 10, 20 and 40 and must have an RMS error below 1e-3 at 40 and an\n"
       << "order log2(e20/e40) above 1.5. Why: with the normalised Brookshaw sums and the linear least-squares\n"
       << "wall values (physics.md, \"Normalisation\" and \"Walls\") all three are second order, so 1.5 separates\n"
       << "that from the first order of a Shepard wall value (measured 0.9–1.0) and from the stalled plain sums;\n"
       << "1e-3 at 40 lies below every plain-sum error and above the measured errors with the margin in the\n"
       << "table (the runs are deterministic, so the margin only absorbs compiler and library differences).\n"
       << "n = 80 is not tested (its runs take half a minute each); with the old numerics the channel flows stalled\n"
       << "there (the sliding rows, physics.md \"Verification\"), with the defaults they converge at order 1.2–1.5.\n\n"
       << "| case | error at 40 | plain sums | bound | order 20 → 40 | plain sums | bound |\n"
       << "|---|---|---|---|---|---|---|\n";
    const auto error_at = [&](const std::string& c, int n) {
        for (const auto& r : rows)
            if (r.the_case == c && r.n == n) return r.e.rms;
        return std::nan("");
    };
    for (const std::string c : {"poiseuille", "couette", "slab-conduction"}) {
        const std::string plain_c = c + " (plain sums)";
        md << "| " << c << " | " << fmt(error_at(c, 40)) << " | " << fmt(error_at(plain_c, 40)) << " | 1e-3 | "
           << fmt(std::log2(error_at(c, 20) / error_at(c, 40)), 2) << " | "
           << fmt(std::log2(error_at(plain_c, 20) / error_at(plain_c, 40)), 2) << " | 1.5 |\n";
    }
    md << "\n## Default numerics against the old ones\n\n"
       << "The same scenes with the numerics before today's defaults (the \"old numerics\" rows). The defaults cost\n"
       << "the channel flows a little at n = 40 and remove the stall at n = 80 (the old numerics measured 9.7e-4 for\n"
       << "Poiseuille and 1.1e-4 for Couette there). Switched off one at a time (2026-12-20, Poiseuille at 40): shifting\n"
       << "accounts for 9.2e-4 → 7.6e-4 and the relative pressure force for 9.2e-4 → 7.3e-4; the gradient correction\n"
       << "and the density diffusion (the density is uniform) change it by less than 0.1 %. The slab does not move.\n\n"
       << "| case | error at 40, defaults | old numerics | defaults / old |\n|---|---|---|---|\n";
    for (const std::string c : {"poiseuille", "couette", "slab-conduction"})
        md << "| " << c << " | " << fmt(error_at(c, 40)) << " | " << fmt(error_at(c + " (old numerics)", 40)) << " | "
           << fmt(error_at(c, 40) / error_at(c + " (old numerics)", 40), 3) << " |\n";
    md << "\n## η = 1e19 Pa s: explicit against the variable inertia method\n\n"
       << "Couette flow across L = 100 km, top wall at 1e-9 m/s, ρ = 1000 kg/m³, Tait c0 = 1 km/s, n = 20. With the\n"
       << "inertia factor ξ the flow is the physical one with ν/ξ (so times scale by ξ; the error is against the series\n"
       << "at t/ξ), and the run spans 1 ξL²/ν in the same number of steps; what ξ buys is the step length.\n\n"
       << "| ξ | step [s] | simulated time [s] | RMS error / v0 | steps | wall time [s] | steps per Myr |\n|---|---|---|---|---|---|---|\n";
    for (const auto& v : vim) {
        const double T = v.xi * mantle.L * mantle.L / mantle.nu;
        md << "| " << fmt(v.xi) << " | " << fmt(T / static_cast<double>(v.e.steps)) << " | " << fmt(T) << " | "
           << fmt(v.e.rms) << " | " << v.e.steps << " | " << fmt(v.e.seconds, 2) << " | "
           << fmt(3.156e13 * static_cast<double>(v.e.steps) / T) << " |\n";
    }
    md << "\n## Time step at planetary scale\n\n"
       << "Liquid iron (Kuwayama EOS) at 40 GPa, 3500 K (ρ = 8377 kg/m³, c_s = 5765 m/s) with η = 1e11 Pa s,\n"
       << "k = 1e13 W/(m K), c_V = 1e3 J/(kg K); h = 1.3 Δx, C_CFL = 0.25, C_visc = C_cond = 0.125.\n\n"
       << "| Δx [m] | dt [s] | limiter | steps per simulated second |\n|---|---|---|---|\n";
    for (const auto& d : dts) md << "| " << d.dx << " | " << fmt(d.dt) << " | " << d.limiter << " | " << fmt(1.0 / d.dt) << " |\n";
    std::cout << "wrote " << out_dir << "/verification-viscous.{csv,md}\n";
    return 0;
}
