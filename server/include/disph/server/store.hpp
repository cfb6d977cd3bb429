// The SQLite job store (docs/server.md): jobs, snapshots and tokens; one connection per Store.
//
// Every connection: WAL, busy_timeout, foreign_keys=ON, synchronous=FULL. Writes run in BEGIN IMMEDIATE
// transactions; the schema is versioned by PRAGMA user_version. A Store may be shared between threads
// (calls are serialised by a mutex); each job worker opens its own.
#pragma once

#include "disph/server/config.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;

namespace disph::server {

struct JobProgress {
    double time = 0.0, t_end = 0.0, dt = 0.0;
    std::uint64_t step = 0, stop_steps = 0;
    std::string limiter;
    double updates_per_second = 0.0, eta_seconds = 0.0;
};

struct JobRecord {
    std::int64_t seq = 0;               // insertion order (the list cursor)
    std::string id, name, state, created;
    std::optional<std::string> started, finished;
    int attempts = 0;
    bool cancel_requested = false;
    JobProgress progress;
    std::uint64_t n_fluid = 0, n_wall = 0;
    std::optional<std::string> reason;
    std::string message;
    std::string spec;                   // normalised spec JSON
    std::optional<std::string> owner;   // the submitting token's name (none: auth was off)
    std::optional<std::string> data_deleted;  // when its directory was deleted (DELETE …/data, retention)
};

struct NewJob {
    std::string id, name, spec, body_hash;
    std::optional<std::string> idempotency_key, owner;
    double t_end = 0.0;
    std::uint64_t stop_steps = 0, n_fluid = 0, n_wall = 0;
};

struct SubmitResult {
    enum class Outcome { created, existing, conflict, queue_full } outcome = Outcome::created;
    JobRecord job;    // the new or existing job (created, existing)
};

struct CancelResult {
    enum class Outcome { dismissed, requested, already_final, missing } outcome = Outcome::missing;
    JobRecord job;
};

struct RetryResult {
    enum class Outcome { retried, not_failed, data_deleted, missing } outcome = Outcome::missing;
    JobRecord job;
};

struct DataDeleteResult {
    enum class Outcome { deleted, not_finished, missing } outcome = Outcome::missing;
    JobRecord job;
};

struct SnapshotRecord {
    std::string name;     // snapshot_NNNN.hdf5
    std::uint64_t size = 0;
    std::string sha256;
    double time = 0.0;
    std::uint64_t step = 0;
    std::string recorded;
};

struct ClaimedJob {
    std::string id, spec;
    int attempts = 0;
};

struct Recovery {
    std::vector<std::string> requeued, failed;
};

struct JobPage {
    std::vector<JobRecord> jobs;
    std::optional<std::int64_t> next_before;   // seq to continue below, if more remain
};

class Store {
  public:
    explicit Store(const std::filesystem::path& db_file);
    ~Store();
    Store(const Store&) = delete;
    Store& operator=(const Store&) = delete;

    static constexpr int schema_version = 3;
    // Brings the schema to schema_version, one BEGIN IMMEDIATE transaction per migration; refuses a newer database.
    void migrate();
    int user_version();

    // Inserts a job unless the idempotency key is known (existing / conflict) or max_queued jobs wait.
    SubmitResult submit(const NewJob& job, std::uint64_t max_queued);
    std::optional<JobRecord> job(const std::string& id);
    // Newest first; owner: only that token's jobs.
    JobPage list(const std::optional<std::string>& state, int limit, std::optional<std::int64_t> before_seq,
                 const std::optional<std::string>& owner = std::nullopt);
    CancelResult cancel(const std::string& id);
    bool cancel_requested(const std::string& id);

    // The atomic claim (§3.5): the oldest accepted job becomes running, attempts + 1.
    std::optional<ClaimedJob> claim();
    void set_particles(const std::string& id, std::uint64_t n_fluid, std::uint64_t n_wall);
    void update_progress(const std::string& id, const JobProgress& p);
    // running -> successful | failed | dismissed.
    void finish(const std::string& id, const std::string& state, const std::optional<std::string>& reason,
                const std::string& message);
    // running -> accepted (graceful shutdown: resumes from its checkpoint on the next start; the start is spared).
    void requeue(const std::string& id, const std::string& message);
    // failed -> accepted: resumes from its newest snapshot, with the whole crash budget again.
    RetryResult retry(const std::string& id);
    // At start-up: jobs left running -> accepted, or failed (attempts-exhausted) after max_attempts starts
    // that were not spared (crashes).
    Recovery recover(int max_attempts);

    // A finished job's data is gone for good: marks it (once) and forgets its snapshots; the caller then
    // deletes the directory. A job with deleted data cannot be retried.
    DataDeleteResult mark_data_deleted(const std::string& id);
    // Finished jobs whose data is kept and that finished at least `days` ago.
    std::vector<std::string> finished_before(double days);

    void record_snapshot(const std::string& job_id, const SnapshotRecord& s);
    std::vector<SnapshotRecord> snapshots(const std::string& job_id);
    std::optional<SnapshotRecord> snapshot(const std::string& job_id, const std::string& name);

    std::map<std::string, std::uint64_t> count_by_state();
    std::map<std::string, std::uint64_t> count_failed_by_reason();
    // Seconds since the stalest job in `state` last changed (accepted: queued or requeued; running: its
    // last progress); none without such a job.
    std::optional<double> stalest_seconds(const std::string& state);

    void add_token(const TokenEntry& t);
    // false: no token of that name.
    bool remove_token(const std::string& name);
    std::vector<TokenEntry> tokens();

  private:
    class Stmt;
    Stmt& stmt(const char* sql);
    void exec(const char* sql);
    // One UPDATE/INSERT with its parameters ?1, ?2, … in a write transaction (defined in store.cpp).
    template <class... Args>
    void write(const char* sql, const Args&... args);
    JobRecord read_job(Stmt& s);
    std::optional<JobRecord> job_locked(const std::string& id);

    std::filesystem::path file_;
    sqlite3* db_ = nullptr;
    std::map<std::string, std::unique_ptr<Stmt>> stmts_;
    std::recursive_mutex mutex_;
    friend class Transaction;
};

}  // namespace disph::server
