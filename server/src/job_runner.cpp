#include "disph/server/job_runner.hpp"

#include "disph/io/atomic_file.hpp"
#include "disph/io/snapshot.hpp"
#include "disph/scenario/scenario.hpp"
#include "disph/server/crypto.hpp"
#include "disph/server/handlers.hpp"
#include "disph/server/uploads.hpp"
#include "disph/sim/runner.hpp"
#include "disph/sim/simulation.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <utility>

namespace disph::server {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

// Appends timestamped lines to DATA/jobs/ID/job.log.
class JobLog {
  public:
    explicit JobLog(const fs::path& file) : out_(file, std::ios::app) {}
    void line(const std::string& text) {
        const std::time_t now = std::time(nullptr);
        std::tm tm{};
        gmtime_r(&now, &tm);
        out_ << std::put_time(&tm, "%Y-%m-%dT%H:%M:%SZ") << ' ' << text << std::endl;
    }

  private:
    std::ofstream out_;
};

bool is_snapshot_hdf5(const fs::path& p) {
    const std::string n = p.filename().string();
    return n.rfind("snapshot_", 0) == 0 && p.extension() == ".hdf5" && is_snapshot_file_name(n);
}

void record(Store& store, const std::string& id, const fs::path& file, double time, std::uint64_t step) {
    SnapshotRecord s;
    s.name = file.filename().string();
    s.size = fs::file_size(file);
    s.sha256 = sha256_file_hex(file);
    s.time = time;
    s.step = step;
    store.record_snapshot(id, s);
}

// Before a resume: removes half-written *.tmp files; writes the XDMF sidecars and the series a crash
// cut off after a snapshot's rename; records snapshots renamed into place but not yet recorded.
void reconcile(Store& store, const std::string& id, const fs::path& dir) {
    std::vector<fs::path> snapshots;
    for (const auto& e : fs::directory_iterator(dir)) {
        if (e.path().extension() == ".tmp") fs::remove(e.path());
        else if (is_snapshot_hdf5(e.path())) snapshots.push_back(e.path());
    }
    std::sort(snapshots.begin(), snapshots.end());
    for (const auto& f : snapshots) {
        if (!fs::exists(fs::path(f).replace_extension(".xmf"))) io::write_xdmf(f);
        if (store.snapshot(id, f.filename().string())) continue;
        const io::SnapshotInfo info = io::read_snapshot_info(f);
        record(store, id, f, info.time, info.step);
    }
    if (!snapshots.empty()) io::write_xdmf_series(dir / "snapshots.xmf", snapshots);
}

// A fresh start: only the log survives.
void clear_outputs(const fs::path& dir) {
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename() != "job.log") fs::remove_all(e.path());
}

// The bytes of a job's directory, for limits.max_output_bytes_per_job, without walking it at every check:
// snapshots and their .xmf never change once renamed into place, so they are counted once (a resumed job's
// at the start, then each as it is written); the files that grow are measured each time.
class OutputUsage {
  public:
    explicit OutputUsage(const fs::path& dir) : dir_(dir) {
        for (const auto& e : fs::directory_iterator(dir))
            if (e.is_regular_file() && !grows(e.path().filename())) written_ += e.file_size();
    }
    void add_snapshot(const fs::path& file) {
        written_ += fs::file_size(file) + size_of(fs::path(file).replace_extension(".xmf"));
    }
    std::uint64_t bytes() const {
        std::uint64_t n = written_;
        for (const char* name : growing) n += size_of(dir_ / name);
        return n;
    }

  private:
    static constexpr std::array growing = {"diagnostics.csv", "job.log", "snapshots.xmf"};
    static bool grows(const fs::path& name) {
        return std::find(growing.begin(), growing.end(), name.string()) != growing.end();
    }
    static std::uint64_t size_of(const fs::path& file) {
        std::error_code ec;
        const auto n = fs::file_size(file, ec);
        return ec ? 0 : n;
    }
    fs::path dir_;
    std::uint64_t written_ = 0;
};

std::string fixed(double v, int digits) {
    std::ostringstream os;
    os << std::setprecision(digits) << v;
    return os.str();
}

}  // namespace

std::optional<fs::path> newest_snapshot(const fs::path& dir) {
    std::optional<fs::path> best;
    if (!fs::is_directory(dir)) return best;
    for (const auto& e : fs::directory_iterator(dir))
        if (is_snapshot_hdf5(e.path()) && (!best || e.path().filename() > best->filename())) best = e.path();
    return best;
}

void truncate_diagnostics(const fs::path& csv, std::uint64_t step) {
    std::ifstream in(csv);
    if (!in) return;
    std::string kept, line;
    bool header = true;
    while (std::getline(in, line)) {
        if (in.eof()) break;  // no newline: a row cut short by the crash
        if (!header) {
            const std::size_t a = line.find(',');
            const std::size_t b = a == std::string::npos ? a : line.find(',', a + 1);
            if (b == std::string::npos || std::stoull(line.substr(a + 1, b - a - 1)) > step) break;
        }
        kept += line + '\n';
        header = false;
    }
    in.close();
    io::write_text_atomically(csv, kept);  // a kill while rewriting must not leave the rows half written
}

JobRunner::JobRunner(const Config& config, fs::path db_file) : config_(config), db_file_(std::move(db_file)) {}

JobRunner::~JobRunner() {
    stop();
    join();
}

void JobRunner::start() {
    for (int i = 0; i < config_.workers; ++i) threads_.emplace_back([this, i] { worker(i); });
}

void JobRunner::wake() { wake_.notify_one(); }

void JobRunner::stop() {
    stopping_ = true;
    wake_.notify_all();
}

void JobRunner::join() {
    for (auto& t : threads_)
        if (t.joinable()) t.join();
    threads_.clear();
}

namespace {

// Counts a worker as busy while it runs a job, however the job ends.
struct BusyWorker {
    explicit BusyWorker(std::atomic<int>& n) : count(n) { ++count; }
    ~BusyWorker() { --count; }
    BusyWorker(const BusyWorker&) = delete;
    BusyWorker& operator=(const BusyWorker&) = delete;
    std::atomic<int>& count;
};

}  // namespace

// A failure outside a job (the store cannot be opened or claimed from) costs the worker a second, never
// its life: the next round opens a fresh connection.
void JobRunner::worker(int index) {
    ++alive_;
    while (!stopping_) {
        try {
            Store store(db_file_);
            while (!stopping_) {
                if (auto job = store.claim()) {
                    const BusyWorker busy(busy_);
                    run_job(store, *job);
                    continue;
                }
                std::unique_lock lock(mutex_);
                wake_.wait_for(lock, std::chrono::seconds(1), [this] { return stopping_.load(); });
            }
        } catch (const std::exception& e) {
            std::cerr << "disphd: worker " << index << ": " << e.what() << "; retrying in 1 s" << std::endl;
            std::unique_lock lock(mutex_);
            wake_.wait_for(lock, std::chrono::seconds(1), [this] { return stopping_.load(); });
        }
    }
    --alive_;
}

void JobRunner::run_job(Store& store, const ClaimedJob& job) {
    try {
        run_claimed(store, job);
    } catch (const std::exception& e) {  // the job directory, its log or its snapshots failed around the engine
        std::cerr << "disphd: job " << job.id << ": " << e.what() << std::endl;
        store.finish(job.id, "failed", "io-error", e.what());
    }
}

void JobRunner::run_claimed(Store& store, const ClaimedJob& job) {
    const fs::path dir = job_dir(config_, job.id);
    fs::create_directories(dir);
    JobLog log(dir / "job.log");
    Scenario sc;
    std::string ic_reference;  // "upload:sha256:..." of the initial conditions; their path stays out of messages
    try {
        sc = parse_scenario(nlohmann::json::parse(job.spec));
        if (sc.initial_conditions) {
            ic_reference = sc.initial_conditions->file;
            sc.initial_conditions->file = resolve_upload(config_, ic_reference);
        }
    } catch (const std::exception& e) {
        log.line(std::string("invalid spec: ") + e.what());
        store.finish(job.id, "failed", "invalid-spec", e.what());
        return;
    }
    RunOptions opt;
    opt.out_dir = dir;
    opt.threads = config_.threads_per_job;
    if (const auto last = newest_snapshot(dir)) {
        reconcile(store, job.id, dir);
        const io::SnapshotInfo info = io::read_snapshot_info(*last);
        truncate_diagnostics(dir / "diagnostics.csv", info.step);
        opt.restart = *last;
        log.line("attempt " + std::to_string(job.attempts) + ": resuming from " + last->filename().string() + " (t = " +
                 fixed(info.time, 6) + " s, step " + std::to_string(info.step) + ")");
    } else {
        clear_outputs(dir);
        log.line("attempt " + std::to_string(job.attempts) + ": starting");
    }

    JobProgress progress;
    progress.t_end = sc.stop.time;
    progress.stop_steps = sc.stop.steps;
    opt.on_progress = [&](const Progress& p) {
        progress.time = p.time;
        progress.step = p.step;
        progress.dt = p.dt;
        progress.limiter = p.limiter;
        progress.updates_per_second = p.updates_per_second;
        progress.eta_seconds = p.eta_seconds;
        store.update_progress(job.id, progress);
        log.line(format_progress(p));
    };
    OutputUsage usage(dir);
    const std::uint64_t quota = config_.limits.max_output_bytes_per_job;
    bool new_snapshot = false;
    auto over_quota = [&]() -> std::optional<std::string> {
        const std::uint64_t bytes = usage.bytes();
        if (bytes <= quota) return std::nullopt;
        return "the job directory holds " + std::to_string(bytes) + " bytes, over the server limit of " +
               std::to_string(quota) + " (limits.max_output_bytes_per_job)";
    };
    auto enforce_quota = [&] {
        if (const auto breach = over_quota()) throw SimulationError("output-quota", *breach);  // no further snapshot
    };
    opt.on_snapshot = [&](const fs::path& file, double time, std::uint64_t step) {
        record(store, job.id, file, time, step);
        usage.add_snapshot(file);
        new_snapshot = true;
        log.line("wrote " + file.filename().string() + " (t = " + fixed(time, 6) + " s, step " + std::to_string(step) + ")");
    };
    const auto t0 = Clock::now();
    auto last_check = t0;
    bool cancel = false, over_time = false;
    opt.should_stop = [&] {
        if (stopping_) return true;
        if (std::exchange(new_snapshot, false)) enforce_quota();  // a snapshot is the big step: at once
        const auto now = Clock::now();
        if (now - last_check < std::chrono::milliseconds(200)) return false;
        last_check = now;
        cancel = store.cancel_requested(job.id);
        over_time = config_.limits.max_run_seconds > 0 &&
                    std::chrono::duration<double>(now - t0).count() > config_.limits.max_run_seconds;
        enforce_quota();  // the diagnostics and the log grow every step
        return cancel || over_time;
    };

    RunResult res;
    try {
        res = run_scenario(sc, opt);
    } catch (const fs::filesystem_error& e) {
        log.line(std::string("error: ") + e.what());
        store.finish(job.id, "failed", "io-error", e.what());
        return;
    } catch (const SpecError& e) {  // the initial conditions do not fit the spec
        std::string message = e.what();
        const std::string path = sc.initial_conditions ? sc.initial_conditions->file : std::string();
        for (auto at = message.find(path); !path.empty() && at != std::string::npos;
             at = message.find(path, at + ic_reference.size()))
            message.replace(at, path.size(), ic_reference);
        log.line("invalid spec: " + message);
        store.finish(job.id, "failed", "invalid-spec", message);
        return;
    } catch (const std::exception& e) {
        log.line(std::string("error: ") + e.what());
        store.finish(job.id, "failed", "internal-error", e.what());
        return;
    }
    store.set_particles(job.id, res.n_fluid, res.n_wall);
    if (res.cancelled()) cancel = cancel || store.cancel_requested(job.id);
    progress.time = res.time;
    progress.step = res.steps;
    progress.eta_seconds = 0;
    if (res.particle_steps_per_second > 0) progress.updates_per_second = res.particle_steps_per_second;
    store.update_progress(job.id, progress);
    const std::string where = "t = " + fixed(res.time, 6) + " s, step " + std::to_string(res.steps);
    if (const auto breach = res.ok() ? over_quota() : std::nullopt) {  // the run ended before a check saw it
        res.stop_reason = "output-quota";
        res.message = *breach;
    }
    // The job directory's run.json, as disph-run writes it; the restart is named inside the directory, not by the
    // server's path.
    write_run_json(dir, sc, res, opt.restart ? std::optional<fs::path>(opt.restart->filename()) : std::nullopt);
    if (res.ok()) {
        log.line("successful (" + res.stop_reason + ") at " + where);
        store.finish(job.id, "successful", res.stop_reason, "finished at " + where);
    } else if (res.cancelled() && cancel) {
        log.line("dismissed at " + where);
        store.finish(job.id, "dismissed", "cancelled", "cancelled at " + where);
    } else if (res.cancelled() && over_time) {
        const std::string msg = "stopped at " + where + ": the run exceeded the server limit of " +
                                fixed(config_.limits.max_run_seconds, 6) + " s wall time";
        log.line(msg);
        store.finish(job.id, "failed", "run-time-limit", msg);
    } else if (res.cancelled()) {
        const std::string msg = "requeued by a server shutdown at " + where + "; resumes from its checkpoint";
        log.line(msg);
        store.requeue(job.id, msg);
    } else {
        log.line("failed (" + res.stop_reason + ") at " + where + ": " + res.message);
        store.finish(job.id, "failed", res.stop_reason, res.message);
    }
}

}  // namespace disph::server
