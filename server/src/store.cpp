#include "disph/server/store.hpp"

#include <sqlite3.h>

#include <array>
#include <sstream>
#include <stdexcept>
#include <string_view>

namespace disph::server {

namespace {

// Migration i brings user_version from i to i + 1.
constexpr std::array<std::string_view, Store::schema_version> migrations = {
    R"sql(
CREATE TABLE jobs(
  seq INTEGER PRIMARY KEY AUTOINCREMENT,
  id TEXT NOT NULL UNIQUE CHECK(length(id) = 16),
  name TEXT NOT NULL,
  idempotency_key TEXT UNIQUE,
  body_hash TEXT NOT NULL,
  spec TEXT NOT NULL,
  state TEXT NOT NULL CHECK(state IN ('accepted','running','successful','failed','dismissed')),
  created TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%SZ','now')),
  started TEXT, finished TEXT, updated TEXT,
  attempts INTEGER NOT NULL DEFAULT 0,
  cancel_requested INTEGER NOT NULL DEFAULT 0,
  p_time REAL NOT NULL DEFAULT 0, p_t_end REAL NOT NULL DEFAULT 0, p_step INTEGER NOT NULL DEFAULT 0,
  p_stop_steps INTEGER NOT NULL DEFAULT 0, p_dt REAL NOT NULL DEFAULT 0, p_limiter TEXT NOT NULL DEFAULT '',
  p_ups REAL NOT NULL DEFAULT 0, p_eta REAL NOT NULL DEFAULT 0,
  n_fluid INTEGER NOT NULL DEFAULT 0, n_wall INTEGER NOT NULL DEFAULT 0,
  reason TEXT, message TEXT NOT NULL DEFAULT '');
CREATE INDEX jobs_state_seq ON jobs(state, seq);
CREATE TABLE snapshots(
  job_id TEXT NOT NULL REFERENCES jobs(id) ON DELETE CASCADE,
  name TEXT NOT NULL,
  size INTEGER NOT NULL, sha256 TEXT NOT NULL, time REAL NOT NULL, step INTEGER NOT NULL,
  recorded TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%SZ','now')),
  PRIMARY KEY(job_id, name));
CREATE TABLE tokens(
  name TEXT PRIMARY KEY, sha256 TEXT NOT NULL UNIQUE, scopes TEXT NOT NULL,
  created TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%SZ','now')));
)sql",
    // spared: starts that do not count against max_attempts (ended by a shutdown, or before a retry);
    // owner: the name of the token that submitted the job (NULL: auth was off).
    R"sql(
ALTER TABLE jobs ADD COLUMN spared INTEGER NOT NULL DEFAULT 0;
ALTER TABLE jobs ADD COLUMN owner TEXT;
CREATE INDEX jobs_owner_seq ON jobs(owner, seq);
)sql",
    // data_deleted: when a finished job's directory was deleted (DELETE /v1/jobs/ID/data or the retention).
    R"sql(
ALTER TABLE jobs ADD COLUMN data_deleted TEXT;
)sql",
};

constexpr const char* job_columns =
    "seq, id, name, state, created, started, finished, attempts, cancel_requested, p_time, p_t_end, p_step, "
    "p_stop_steps, p_dt, p_limiter, p_ups, p_eta, n_fluid, n_wall, reason, message, spec, owner, data_deleted";
constexpr int job_column_count = 24;  // the index of a column selected after job_columns

constexpr int application_id = 0x44495350;  // "DISP"

[[noreturn]] void fail(sqlite3* db, const std::string& what) {
    throw std::runtime_error("SQLite: " + what + ": " + (db ? sqlite3_errmsg(db) : "no connection"));
}

}  // namespace

class Store::Stmt {
  public:
    Stmt(sqlite3* db, const char* sql) : db_(db) {
        if (sqlite3_prepare_v3(db, sql, -1, SQLITE_PREPARE_PERSISTENT, &s_, nullptr) != SQLITE_OK) fail(db, sql);
    }
    ~Stmt() { sqlite3_finalize(s_); }
    Stmt& reset() {
        sqlite3_reset(s_);
        sqlite3_clear_bindings(s_);
        return *this;
    }
    Stmt& bind(int i, const std::string& v) {
        sqlite3_bind_text(s_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
        return *this;
    }
    Stmt& bind(int i, const std::optional<std::string>& v) {
        if (v) return bind(i, *v);
        sqlite3_bind_null(s_, i);
        return *this;
    }
    Stmt& bind(int i, double v) {
        sqlite3_bind_double(s_, i, v);
        return *this;
    }
    Stmt& bind(int i, std::int64_t v) {
        sqlite3_bind_int64(s_, i, v);
        return *this;
    }
    Stmt& bind(int i, std::uint64_t v) { return bind(i, static_cast<std::int64_t>(v)); }
    Stmt& bind(int i, int v) { return bind(i, static_cast<std::int64_t>(v)); }
    // true: a row is ready; false: done.
    bool step() {
        const int rc = sqlite3_step(s_);
        if (rc == SQLITE_ROW) return true;
        if (rc == SQLITE_DONE) return false;
        const std::string msg = sqlite3_errmsg(db_);
        sqlite3_reset(s_);
        throw std::runtime_error("SQLite: " + std::string(sqlite3_sql(s_)).substr(0, 60) + ": " + msg);
    }
    void run() {
        while (step()) {
        }
    }
    std::string text(int c) const {
        const auto* p = sqlite3_column_text(s_, c);
        return p ? std::string(reinterpret_cast<const char*>(p), static_cast<std::size_t>(sqlite3_column_bytes(s_, c))) : std::string();
    }
    std::optional<std::string> opt_text(int c) const {
        if (sqlite3_column_type(s_, c) == SQLITE_NULL) return std::nullopt;
        return text(c);
    }
    std::int64_t i64(int c) const { return sqlite3_column_int64(s_, c); }
    bool is_null(int c) const { return sqlite3_column_type(s_, c) == SQLITE_NULL; }
    std::uint64_t u64(int c) const { return static_cast<std::uint64_t>(sqlite3_column_int64(s_, c)); }
    double real(int c) const { return sqlite3_column_double(s_, c); }

  private:
    sqlite3* db_;
    sqlite3_stmt* s_ = nullptr;
};

// BEGIN IMMEDIATE ... COMMIT; rolls back unless committed.
class Transaction {
  public:
    explicit Transaction(Store& s) : s_(s) { s_.exec("BEGIN IMMEDIATE"); }
    ~Transaction() {
        if (!done_) sqlite3_exec(s_.db_, "ROLLBACK", nullptr, nullptr, nullptr);
    }
    void commit() {
        s_.exec("COMMIT");
        done_ = true;
    }

  private:
    Store& s_;
    bool done_ = false;
};

Store::Store(const std::filesystem::path& db_file) : file_(db_file) {
    if (sqlite3_open_v2(db_file.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX, nullptr) !=
        SQLITE_OK) {
        const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
        sqlite3_close_v2(db_);
        throw std::runtime_error("SQLite: cannot open " + db_file.string() + ": " + msg);
    }
    sqlite3_busy_timeout(db_, 10000);
    exec("PRAGMA journal_mode=WAL");
    exec("PRAGMA foreign_keys=ON");
    exec("PRAGMA synchronous=FULL");
}

Store::~Store() {
    stmts_.clear();
    sqlite3_close_v2(db_);
}

void Store::exec(const char* sql) {
    char* err = nullptr;
    if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
        const std::string msg = err ? err : sqlite3_errmsg(db_);
        sqlite3_free(err);
        throw std::runtime_error("SQLite: " + std::string(sql).substr(0, 60) + ": " + msg);
    }
}

Store::Stmt& Store::stmt(const char* sql) {
    auto it = stmts_.find(sql);
    if (it == stmts_.end()) it = stmts_.emplace(sql, std::make_unique<Stmt>(db_, sql)).first;
    return it->second->reset();
}

int Store::user_version() {
    std::lock_guard lock(mutex_);
    Stmt& s = stmt("PRAGMA user_version");
    s.step();
    const int v = static_cast<int>(s.i64(0));
    s.reset();  // ends the read transaction: an open statement would pin this connection to an old snapshot
    return v;
}

void Store::migrate() {
    std::lock_guard lock(mutex_);
    const int v = user_version();
    if (v > schema_version)
        throw std::runtime_error(file_.string() + ": database schema version " + std::to_string(v) +
                                 " is newer than this disphd (" + std::to_string(schema_version) + ")");
    for (int i = v; i < schema_version; ++i) {
        Transaction tx(*this);
        exec(std::string(migrations[static_cast<std::size_t>(i)]).c_str());
        exec(("PRAGMA user_version = " + std::to_string(i + 1)).c_str());
        exec(("PRAGMA application_id = " + std::to_string(application_id)).c_str());
        tx.commit();
    }
}

JobRecord Store::read_job(Stmt& s) {
    JobRecord j;
    j.seq = s.i64(0);
    j.id = s.text(1);
    j.name = s.text(2);
    j.state = s.text(3);
    j.created = s.text(4);
    j.started = s.opt_text(5);
    j.finished = s.opt_text(6);
    j.attempts = static_cast<int>(s.i64(7));
    j.cancel_requested = s.i64(8) != 0;
    j.progress.time = s.real(9);
    j.progress.t_end = s.real(10);
    j.progress.step = s.u64(11);
    j.progress.stop_steps = s.u64(12);
    j.progress.dt = s.real(13);
    j.progress.limiter = s.text(14);
    j.progress.updates_per_second = s.real(15);
    j.progress.eta_seconds = s.real(16);
    j.n_fluid = s.u64(17);
    j.n_wall = s.u64(18);
    j.reason = s.opt_text(19);
    j.message = s.text(20);
    j.spec = s.text(21);
    j.owner = s.opt_text(22);
    j.data_deleted = s.opt_text(23);
    return j;
}

std::optional<JobRecord> Store::job_locked(const std::string& id) {
    static const std::string sql = std::string("SELECT ") + job_columns + " FROM jobs WHERE id = ?1";
    Stmt& s = stmt(sql.c_str());
    s.bind(1, id);
    if (!s.step()) return std::nullopt;
    JobRecord j = read_job(s);
    s.reset();
    return j;
}

std::optional<JobRecord> Store::job(const std::string& id) {
    std::lock_guard lock(mutex_);
    return job_locked(id);
}

SubmitResult Store::submit(const NewJob& job, std::uint64_t max_queued) {
    std::lock_guard lock(mutex_);
    Transaction tx(*this);
    SubmitResult out;
    if (job.idempotency_key) {
        static const std::string sql = std::string("SELECT ") + job_columns + ", body_hash FROM jobs WHERE idempotency_key = ?1";
        Stmt& s = stmt(sql.c_str());
        s.bind(1, *job.idempotency_key);
        if (s.step()) {
            out.job = read_job(s);
            out.outcome = s.text(job_column_count) == job.body_hash ? SubmitResult::Outcome::existing : SubmitResult::Outcome::conflict;
            s.reset();
            return out;
        }
    }
    Stmt& count = stmt("SELECT count(*) FROM jobs WHERE state = 'accepted'");
    count.step();
    const auto queued = count.u64(0);
    count.reset();
    if (queued >= max_queued) {
        out.outcome = SubmitResult::Outcome::queue_full;
        return out;
    }
    stmt("INSERT INTO jobs(id, name, idempotency_key, body_hash, spec, state, p_t_end, p_stop_steps, n_fluid, n_wall, message, "
         "owner) VALUES(?1, ?2, ?3, ?4, ?5, 'accepted', ?6, ?7, ?8, ?9, 'queued', ?10)")
        .bind(1, job.id)
        .bind(2, job.name)
        .bind(3, job.idempotency_key)
        .bind(4, job.body_hash)
        .bind(5, job.spec)
        .bind(6, job.t_end)
        .bind(7, job.stop_steps)
        .bind(8, job.n_fluid)
        .bind(9, job.n_wall)
        .bind(10, job.owner)
        .run();
    out.job = *job_locked(job.id);
    tx.commit();
    return out;
}

JobPage Store::list(const std::optional<std::string>& state, int limit, std::optional<std::int64_t> before_seq,
                    const std::optional<std::string>& owner) {
    std::lock_guard lock(mutex_);
    static const std::string sql = std::string("SELECT ") + job_columns +
                                   " FROM jobs WHERE (?1 IS NULL OR state = ?1) AND seq < ?2 AND (?4 IS NULL OR owner = ?4) "
                                   "ORDER BY seq DESC LIMIT ?3";
    Stmt& s = stmt(sql.c_str());
    s.bind(1, state).bind(2, before_seq.value_or(std::numeric_limits<std::int64_t>::max())).bind(3, limit + 1).bind(4, owner);
    JobPage page;
    while (s.step()) page.jobs.push_back(read_job(s));
    if (page.jobs.size() > static_cast<std::size_t>(limit)) {
        page.jobs.pop_back();
        page.next_before = page.jobs.back().seq;
    }
    return page;
}

CancelResult Store::cancel(const std::string& id) {
    std::lock_guard lock(mutex_);
    Transaction tx(*this);
    CancelResult out;
    auto j = job_locked(id);
    if (!j) return out;
    if (j->state == "accepted") {
        stmt("UPDATE jobs SET state = 'dismissed', reason = 'cancelled', message = 'cancelled before it started', "
             "finished = strftime('%Y-%m-%dT%H:%M:%SZ','now'), updated = finished WHERE id = ?1")
            .bind(1, id)
            .run();
        out.outcome = CancelResult::Outcome::dismissed;
    } else if (j->state == "running") {
        stmt("UPDATE jobs SET cancel_requested = 1, message = 'cancel requested', "
             "updated = strftime('%Y-%m-%dT%H:%M:%SZ','now') WHERE id = ?1")
            .bind(1, id)
            .run();
        out.outcome = CancelResult::Outcome::requested;
    } else {
        out.outcome = CancelResult::Outcome::already_final;
    }
    out.job = *job_locked(id);
    tx.commit();
    return out;
}

bool Store::cancel_requested(const std::string& id) {
    std::lock_guard lock(mutex_);
    Stmt& s = stmt("SELECT cancel_requested FROM jobs WHERE id = ?1");
    s.bind(1, id);
    const bool r = s.step() && s.i64(0) != 0;
    s.reset();
    return r;
}

std::optional<ClaimedJob> Store::claim() {
    std::lock_guard lock(mutex_);
    Transaction tx(*this);
    Stmt& s = stmt(
        "UPDATE jobs SET state = 'running', started = coalesce(started, strftime('%Y-%m-%dT%H:%M:%SZ','now')), "
        "updated = strftime('%Y-%m-%dT%H:%M:%SZ','now'), attempts = attempts + 1, message = 'running' "
        "WHERE id = (SELECT id FROM jobs WHERE state = 'accepted' ORDER BY seq LIMIT 1) AND state = 'accepted' "
        "RETURNING id, spec, attempts");
    std::optional<ClaimedJob> out;
    if (s.step()) out = ClaimedJob{s.text(0), s.text(1), static_cast<int>(s.i64(2))};
    s.reset();
    tx.commit();
    return out;
}

template <class... Args>
void Store::write(const char* sql, const Args&... args) {
    std::lock_guard lock(mutex_);
    Transaction tx(*this);
    Stmt& s = stmt(sql);
    int index = 0;
    (s.bind(++index, args), ...);
    s.run();
    tx.commit();
}

void Store::set_particles(const std::string& id, std::uint64_t n_fluid, std::uint64_t n_wall) {
    write("UPDATE jobs SET n_fluid = ?2, n_wall = ?3 WHERE id = ?1", id, n_fluid, n_wall);
}

void Store::update_progress(const std::string& id, const JobProgress& p) {
    write("UPDATE jobs SET p_time = ?2, p_t_end = ?3, p_step = ?4, p_dt = ?5, p_limiter = ?6, p_ups = ?7, p_eta = ?8, "
          "updated = strftime('%Y-%m-%dT%H:%M:%SZ','now') WHERE id = ?1 AND state = 'running'",
          id, p.time, p.t_end, p.step, p.dt, p.limiter, p.updates_per_second, p.eta_seconds);
}

void Store::finish(const std::string& id, const std::string& state, const std::optional<std::string>& reason,
                   const std::string& message) {
    write("UPDATE jobs SET state = ?2, reason = ?3, message = ?4, p_eta = 0, "
          "finished = strftime('%Y-%m-%dT%H:%M:%SZ','now'), updated = finished WHERE id = ?1 AND state = 'running'",
          id, state, reason, message);
}

void Store::requeue(const std::string& id, const std::string& message) {
    write("UPDATE jobs SET state = 'accepted', spared = spared + 1, message = ?2, "
          "updated = strftime('%Y-%m-%dT%H:%M:%SZ','now') WHERE id = ?1 AND state = 'running'",
          id, message);
}

RetryResult Store::retry(const std::string& id) {
    std::lock_guard lock(mutex_);
    Transaction tx(*this);
    RetryResult out;
    auto j = job_locked(id);
    if (!j) return out;
    out.outcome = j->data_deleted ? RetryResult::Outcome::data_deleted : RetryResult::Outcome::not_failed;
    if (j->state == "failed" && !j->data_deleted) {
        stmt("UPDATE jobs SET state = 'accepted', spared = attempts, reason = NULL, finished = NULL, "
             "message = 'retry requested; resumes from its last snapshot', updated = strftime('%Y-%m-%dT%H:%M:%SZ','now') "
             "WHERE id = ?1")
            .bind(1, id)
            .run();
        out.outcome = RetryResult::Outcome::retried;
    }
    out.job = *job_locked(id);
    tx.commit();
    return out;
}

Recovery Store::recover(int max_attempts) {
    std::lock_guard lock(mutex_);
    Transaction tx(*this);
    Stmt& s = stmt(
        "UPDATE jobs SET "
        "state = CASE WHEN cancel_requested THEN 'dismissed' WHEN attempts - spared >= ?1 THEN 'failed' ELSE 'accepted' END, "
        "reason = CASE WHEN cancel_requested THEN 'cancelled' WHEN attempts - spared >= ?1 THEN 'attempts-exhausted' ELSE reason END, "
        "message = CASE WHEN cancel_requested THEN 'cancelled (the server stopped meanwhile)' "
        "WHEN attempts - spared >= ?1 THEN 'interrupted by server crashes ' || (attempts - spared) || ' times; "
        "POST /v1/jobs/' || id || '/retry resumes it from its last snapshot' "
        "ELSE 'interrupted by a server restart; resumes from its last snapshot' END, "
        "finished = CASE WHEN cancel_requested OR attempts - spared >= ?1 THEN strftime('%Y-%m-%dT%H:%M:%SZ','now') END, "
        "updated = strftime('%Y-%m-%dT%H:%M:%SZ','now') "
        "WHERE state = 'running' RETURNING id, state");
    s.bind(1, max_attempts);
    Recovery r;
    while (s.step()) (s.text(1) == "accepted" ? r.requeued : r.failed).push_back(s.text(0));
    tx.commit();
    return r;
}

void Store::record_snapshot(const std::string& job_id, const SnapshotRecord& snap) {
    write("INSERT INTO snapshots(job_id, name, size, sha256, time, step) VALUES(?1, ?2, ?3, ?4, ?5, ?6) "
          "ON CONFLICT(job_id, name) DO UPDATE SET size = excluded.size, sha256 = excluded.sha256, time = excluded.time, "
          "step = excluded.step, recorded = excluded.recorded",
          job_id, snap.name, snap.size, snap.sha256, snap.time, snap.step);
}

namespace {
constexpr const char* snapshot_columns = "name, size, sha256, time, step, recorded";
}

std::vector<SnapshotRecord> Store::snapshots(const std::string& job_id) {
    std::lock_guard lock(mutex_);
    static const std::string sql = std::string("SELECT ") + snapshot_columns + " FROM snapshots WHERE job_id = ?1 ORDER BY name";
    Stmt& s = stmt(sql.c_str());
    s.bind(1, job_id);
    std::vector<SnapshotRecord> out;
    while (s.step()) out.push_back({s.text(0), s.u64(1), s.text(2), s.real(3), s.u64(4), s.text(5)});
    return out;
}

std::optional<SnapshotRecord> Store::snapshot(const std::string& job_id, const std::string& name) {
    std::lock_guard lock(mutex_);
    static const std::string sql = std::string("SELECT ") + snapshot_columns + " FROM snapshots WHERE job_id = ?1 AND name = ?2";
    Stmt& s = stmt(sql.c_str());
    s.bind(1, job_id).bind(2, name);
    std::optional<SnapshotRecord> out;
    if (s.step()) out = SnapshotRecord{s.text(0), s.u64(1), s.text(2), s.real(3), s.u64(4), s.text(5)};
    s.reset();
    return out;
}

DataDeleteResult Store::mark_data_deleted(const std::string& id) {
    std::lock_guard lock(mutex_);
    Transaction tx(*this);
    DataDeleteResult out;
    auto j = job_locked(id);
    if (!j) return out;
    out.outcome = DataDeleteResult::Outcome::not_finished;
    if (j->state == "successful" || j->state == "failed" || j->state == "dismissed") {
        stmt("UPDATE jobs SET data_deleted = coalesce(data_deleted, strftime('%Y-%m-%dT%H:%M:%SZ','now')) WHERE id = ?1")
            .bind(1, id)
            .run();
        stmt("DELETE FROM snapshots WHERE job_id = ?1").bind(1, id).run();
        out.outcome = DataDeleteResult::Outcome::deleted;
    }
    out.job = *job_locked(id);
    tx.commit();
    return out;
}

std::vector<std::string> Store::finished_before(double days) {
    std::lock_guard lock(mutex_);
    Stmt& s = stmt("SELECT id FROM jobs WHERE state IN ('successful', 'failed', 'dismissed') AND data_deleted IS NULL "
                   "AND unixepoch(finished) <= unixepoch('now') - ?1 ORDER BY seq");
    s.bind(1, days * 86400.0);
    std::vector<std::string> out;
    while (s.step()) out.push_back(s.text(0));
    return out;
}

std::map<std::string, std::uint64_t> Store::count_by_state() {
    std::lock_guard lock(mutex_);
    std::map<std::string, std::uint64_t> out{{"accepted", 0}, {"running", 0}, {"successful", 0}, {"failed", 0}, {"dismissed", 0}};
    Stmt& s = stmt("SELECT state, count(*) FROM jobs GROUP BY state");
    while (s.step()) out[s.text(0)] = s.u64(1);
    return out;
}

std::map<std::string, std::uint64_t> Store::count_failed_by_reason() {
    std::lock_guard lock(mutex_);
    std::map<std::string, std::uint64_t> out;
    Stmt& s = stmt("SELECT coalesce(reason, ''), count(*) FROM jobs WHERE state = 'failed' GROUP BY reason");
    while (s.step()) out[s.text(0)] = s.u64(1);
    return out;
}

std::optional<double> Store::stalest_seconds(const std::string& state) {
    std::lock_guard lock(mutex_);
    Stmt& s = stmt("SELECT max(unixepoch('now') - unixepoch(coalesce(updated, created))) FROM jobs WHERE state = ?1");
    s.bind(1, state);
    std::optional<double> out;
    if (s.step() && !s.is_null(0)) out = static_cast<double>(s.i64(0));
    s.reset();
    return out;
}

void Store::add_token(const TokenEntry& t) {
    std::lock_guard lock(mutex_);
    std::string scopes;
    for (const auto& sc : t.scopes) scopes += (scopes.empty() ? "" : ",") + sc;
    Transaction tx(*this);
    stmt("INSERT INTO tokens(name, sha256, scopes) VALUES(?1, ?2, ?3)").bind(1, t.name).bind(2, t.sha256).bind(3, scopes).run();
    tx.commit();
}

bool Store::remove_token(const std::string& name) {
    std::lock_guard lock(mutex_);
    Transaction tx(*this);
    stmt("DELETE FROM tokens WHERE name = ?1").bind(1, name).run();
    const bool removed = sqlite3_changes(db_) > 0;
    tx.commit();
    return removed;
}

std::vector<TokenEntry> Store::tokens() {
    std::lock_guard lock(mutex_);
    Stmt& s = stmt("SELECT name, sha256, scopes FROM tokens ORDER BY name");
    std::vector<TokenEntry> out;
    while (s.step()) {
        TokenEntry t{s.text(0), s.text(1), {}};
        std::stringstream ss(s.text(2));
        for (std::string sc; std::getline(ss, sc, ',');) t.scopes.push_back(sc);
        out.push_back(std::move(t));
    }
    return out;
}

}  // namespace disph::server
