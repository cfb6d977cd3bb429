// disph-run: runs one scenario spec with the engine alone (README.md, "Running a scenario").
#include "disph/parallel/wait_policy.hpp"
#include "disph/scenario/json_bounds.hpp"
#include "disph/scenario/scenario.hpp"
#include "disph/sim/estimate.hpp"
#include "disph/sim/runner.hpp"
#include "disph/version.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>
#include <iterator>

namespace {

constexpr int exit_bad_input = 2;
constexpr int exit_run_failed = 3;

nlohmann::json read_spec(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot open");
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    try {
        return disph::parse_json_bounded(text);
    } catch (const nlohmann::json::exception& e) {
        throw std::runtime_error(path + ": malformed JSON: " + e.what());
    } catch (const disph::JsonDepthError& e) {
        throw std::runtime_error(path + ": " + e.what());
    }
}

}  // namespace

int main(int argc, char** argv) {
    disph::parallel::reexec_with_passive_wait(argv);
    CLI::App app{"disph-run: run a DISPH/SSPH scenario and write HDF5 snapshots, diagnostics.csv and run.json"};
    std::string spec_path, out_dir, restart;
    std::vector<std::string> sets;
    int threads = 0;
    bool quiet = false, estimate = false;
    app.add_option("SPEC", spec_path, "scenario spec (JSON, see schemas/scenario.schema.json)")->required();
    auto* out_option = app.add_option("--out", out_dir, "output directory (required unless --estimate)");
    app.add_option("--set", sets, "override one value by JSON pointer, e.g. --set /numerics/scheme=disph-raw")
        ->take_all();
    app.add_option("--threads", threads, "OpenMP threads (default: OMP_NUM_THREADS, else the CPUs the affinity mask and cgroup quota allow)")->check(CLI::PositiveNumber);
    app.add_option("--restart", restart, "continue from a snapshot written by an earlier run");
    app.add_flag("--quiet", quiet, "no progress lines on stderr");
    app.add_flag("--estimate", estimate,
                 "print the predicted particles, steps, memory and time as JSON and exit without running")
        ->excludes(out_option);
    app.set_version_flag("--version", disph::code_version);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
        std::cerr << "disph-run: error: " << e.what() << " (see --help)\n";
        return exit_bad_input;
    }
    if (!estimate && out_dir.empty()) {
        std::cerr << "disph-run: error: --out is required (see --help)\n";
        return exit_bad_input;
    }

    disph::Scenario sc;
    try {
        nlohmann::json spec = read_spec(spec_path);
        for (const auto& s : sets) disph::apply_override(spec, s);
        sc = disph::parse_scenario(spec);
    } catch (const std::exception& e) {
        std::cerr << "disph-run: error: " << e.what() << '\n';
        return exit_bad_input;
    }

    if (estimate) {
        try {
            std::cout << disph::to_json(disph::estimate_run(sc, threads)).dump(2) << '\n';
        } catch (const disph::SpecError& e) {
            std::cerr << "disph-run: error: " << e.what() << '\n';
            return exit_bad_input;
        } catch (const std::exception& e) {  // the initial state cannot be evaluated (SimulationError)
            std::cerr << "disph-run: error: initial state: " << e.what() << '\n';
            return exit_run_failed;
        }
        return 0;
    }

    disph::RunOptions opt;
    opt.out_dir = out_dir;
    opt.threads = threads;
    if (!restart.empty()) opt.restart = restart;
    if (!quiet) opt.on_progress = [](const disph::Progress& p) { std::cerr << disph::format_progress(p) << '\n'; };
    try {
        const disph::RunResult r = disph::run_scenario(sc, opt);
        disph::write_run_json(opt.out_dir, sc, r, opt.restart);
        if (!r.ok()) {
            std::cerr << "disph-run: run stopped (" << r.stop_reason << "): " << r.message << '\n';
            return exit_run_failed;
        }
        if (!quiet)
            std::cerr << "disph-run: done, t = " << r.time << " s after " << r.steps << " steps, "
                      << r.particle_steps_per_second << " particle-steps/s; output in " << out_dir << '\n';
    } catch (const disph::SpecError& e) {  // found while building the scene, e.g. a state outside the EOS
        std::cerr << "disph-run: error: " << e.what() << '\n';
        return exit_bad_input;
    } catch (const std::exception& e) {
        std::cerr << "disph-run: error: " << e.what() << '\n';
        return 1;
    }
    return 0;
}
