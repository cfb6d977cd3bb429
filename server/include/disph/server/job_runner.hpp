// The job worker pool: claims accepted jobs from SQLite and runs them with the engine, never on I/O threads.
//
// Each worker has its own SQLite connection. A job resumes from the newest snapshot in its directory
// (a crash or a shutdown left it there) or starts from t = 0. Progress reaches SQLite about once a
// second; snapshots are hashed and recorded as soon as the engine has renamed them into place.
#pragma once

#include "disph/server/config.hpp"
#include "disph/server/store.hpp"

#include <atomic>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <thread>
#include <vector>

namespace disph::server {

class JobRunner {
  public:
    JobRunner(const Config& config, std::filesystem::path db_file);
    ~JobRunner();

    void start();
    // A job was queued: wake an idle worker.
    void wake();
    // Running jobs stop at their next step with a checkpoint and go back to accepted; workers exit.
    void stop();
    void join();

    // Runs one claimed job to its end (public for tests); a filesystem error fails it with reason io-error.
    void run_job(Store& store, const ClaimedJob& job);
    // Worker threads running (a worker outlives every error; fewer than configured only while starting or stopping).
    int alive() const { return alive_.load(); }
    // Workers running a job.
    int busy() const { return busy_.load(); }

  private:
    void worker(int index);
    void run_claimed(Store& store, const ClaimedJob& job);

    const Config& config_;
    std::filesystem::path db_file_;
    std::atomic<bool> stopping_{false};
    std::atomic<int> alive_{0}, busy_{0};
    std::mutex mutex_;
    std::condition_variable wake_;
    std::vector<std::thread> threads_;
};

// The newest snapshot_NNNN.hdf5 of a job directory, if any.
std::optional<std::filesystem::path> newest_snapshot(const std::filesystem::path& dir);

// Keeps the header and the rows of diagnostics.csv up to and including `step` (rows of a crashed
// attempt after the checkpoint would otherwise appear twice after the restart).
void truncate_diagnostics(const std::filesystem::path& csv, std::uint64_t step);

}  // namespace disph::server
