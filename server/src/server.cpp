#include "disph/server/server.hpp"

#include "disph/server/auth.hpp"
#include "disph/server/data_lock.hpp"
#include "disph/server/handlers.hpp"
#include "disph/server/job_data.hpp"
#include "disph/server/job_runner.hpp"
#include "disph/server/metrics.hpp"
#include "disph/server/store.hpp"
#include "session.hpp"

#include <iostream>
#include <thread>

namespace disph::server {

namespace fs = std::filesystem;

struct Server::Impl {
    Config config;
    std::optional<DataLock> lock;
    fs::path db_file;
    std::unique_ptr<Store> store;   // the HTTP side's connection
    Metrics metrics;
    Authenticator auth;
    std::unique_ptr<JobRunner> runner;
    std::unique_ptr<Context> ctx;
    std::unique_ptr<SharedState> shared;
    net::io_context ioc;
    net::thread_pool handlers{2};
    tcp::endpoint endpoint;
    std::optional<tcp::acceptor> acceptor;
    net::signal_set signals{ioc, SIGINT, SIGTERM};
    net::steady_timer drain_timer{ioc};
    net::steady_timer retention_timer{ioc};
    std::chrono::steady_clock::time_point drain_started;

    explicit Impl(Config c) : config(std::move(c)), ioc(std::max(1, config.io_threads)) {}

    void do_accept() {
        acceptor->async_accept(net::make_strand(ioc), [this](beast::error_code ec, tcp::socket socket) {
            if (ec == net::error::operation_aborted || !acceptor->is_open()) return;
            if (ec) {
                std::cerr << "disphd: accept: " << ec.message() << std::endl;
            } else {
                beast::error_code peer_ec;
                const auto peer = socket.remote_endpoint(peer_ec).address();
                const bool over = shared->open.load() >= config.limits.max_connections ||
                                  shared->connections_from(peer) >= config.limits.max_connections_per_client;
                auto s = std::make_shared<Session>(std::move(socket), *shared);
                shared->add(s);
                s->run(over);
            }
            do_accept();
        });
    }

    // Every retention.check_seconds, in the handler pool: delete the data of jobs past the retention.
    void schedule_retention() {
        if (!(config.retention.finished_days > 0.0)) return;
        retention_timer.expires_after(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
            std::chrono::duration<double>(config.retention.check_seconds)));
        retention_timer.async_wait([this](beast::error_code ec) {
            if (ec) return;
            net::post(handlers, [this] {
                try {
                    if (const int n = apply_retention(config, *store))
                        std::cerr << "disphd: retention: deleted the data of " << n << " jobs" << std::endl;
                } catch (const std::exception& e) {
                    std::cerr << "disphd: retention: " << e.what() << std::endl;
                }
            });
            schedule_retention();
        });
    }

    void begin_shutdown() {
        std::cerr << "disphd: shutting down: no new connections, running jobs checkpoint and are requeued" << std::endl;
        shared->draining = true;
        beast::error_code ec;
        acceptor->close(ec);
        retention_timer.cancel();
        runner->stop();
        shared->close_idle_sessions();
        drain_started = std::chrono::steady_clock::now();
        check_drained();
    }

    void check_drained() {
        const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - drain_started).count();
        if (shared->open.load() == 0 || waited > config.timeouts.shutdown_grace_seconds) {
            ioc.stop();
            return;
        }
        drain_timer.expires_after(std::chrono::milliseconds(50));
        drain_timer.async_wait([this](beast::error_code) { check_drained(); });
    }
};

namespace {

tcp::endpoint resolve(const std::string& host, unsigned short port) {
    beast::error_code ec;
    const auto addr = net::ip::make_address(host, ec);
    if (!ec) return {addr, port};
    net::io_context ioc;
    tcp::resolver r(ioc);
    const auto results = r.resolve(host, std::to_string(port), ec);
    if (ec || results.empty()) throw std::runtime_error("cannot resolve listen host '" + host + "'");
    return *results.begin();
}

}  // namespace

Server::Server(Config config) : impl_(std::make_unique<Impl>(std::move(config))) {
    Impl& m = *impl_;
    const auto [host, port] = split_host_port(m.config.listen);
    m.endpoint = resolve(host, port);
    fs::create_directories(m.config.data / "jobs");
    m.lock.emplace(m.config.data);
    m.db_file = m.config.data / "disphd.db";
    m.store = std::make_unique<Store>(m.db_file);
    m.store->migrate();
    m.auth = Authenticator(m.config.tokens, [&m] { return m.store->tokens(); });
    if (!m.endpoint.address().is_loopback() && !m.auth.enabled())
        throw std::invalid_argument("listening on " + m.endpoint.address().to_string() +
                                 " (beyond loopback) needs bearer tokens: add one with 'disphd token add --scopes "
                                 "read,submit --data " +
                                 m.config.data.string() + "' or in the config file");
    const Recovery rec = m.store->recover(m.config.max_attempts);
    for (const auto& id : rec.requeued) std::cerr << "disphd: job " << id << " was running: requeued to resume" << std::endl;
    for (const auto& id : rec.failed) std::cerr << "disphd: job " << id << " was running: failed or dismissed" << std::endl;
    m.runner = std::make_unique<JobRunner>(m.config, m.db_file);
    m.ctx = std::make_unique<Context>(Context{m.config, *m.store, m.metrics, m.auth});
    m.shared = std::make_unique<SharedState>(*m.ctx, m.handlers);
    m.ctx->job_queued = [&m] { m.runner->wake(); };
    m.ctx->open_connections = [&m] { return m.shared->open.load(); };
    m.ctx->workers_alive = [&m] { return m.runner->alive(); };
    m.ctx->workers_busy = [&m] { return m.runner->busy(); };
}

Server::~Server() = default;

int Server::run() {
    Impl& m = *impl_;
    m.acceptor.emplace(net::make_strand(m.ioc));
    m.acceptor->open(m.endpoint.protocol());
    m.acceptor->set_option(net::socket_base::reuse_address(true));
    m.acceptor->bind(m.endpoint);
    m.acceptor->listen(net::socket_base::max_listen_connections);
    const auto local = m.acceptor->local_endpoint();
    const std::string host = local.address().is_v6() ? "[" + local.address().to_string() + "]" : local.address().to_string();
    std::cout << "listening on " << host << ":" << local.port() << std::endl;

    m.signals.async_wait([&m](beast::error_code ec, int) {
        if (!ec) m.begin_shutdown();
    });
    m.do_accept();
    m.schedule_retention();
    m.runner->start();

    auto serve = [&m] {
        for (;;) {
            try {
                m.ioc.run();
                return;
            } catch (const std::exception& e) {
                std::cerr << "disphd: I/O thread: " << e.what() << std::endl;
            }
        }
    };
    std::vector<std::thread> io;
    for (int i = 1; i < m.config.io_threads; ++i) io.emplace_back(serve);
    serve();
    for (auto& t : io) t.join();
    m.handlers.join();
    m.runner->stop();
    m.runner->join();
    std::cerr << "disphd: stopped" << std::endl;
    return 0;
}

}  // namespace disph::server
