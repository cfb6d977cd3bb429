// One HTTP connection: header first (413 before the body), then the body, the handler, the response.
// Timeouts per read and per written chunk; downloads stream from the file in 256 KiB chunks.
#pragma once

#include "disph/server/handlers.hpp"
#include "disph/server/http_types.hpp"
#include "disph/server/rate_limiter.hpp"

#include <utility>  // before Asio (Boost 1.74 with GCC 12)

// GCC 12 under -fsanitize=address reports a false -Wmaybe-uninitialized where Beast's basic_parser returns
// boost::none from content_length_unchecked (an empty optional's storage, never read: GCC bug 80635).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

#include <atomic>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

namespace disph::server {

namespace net = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = net::ip::tcp;

class Session;

// What all sessions share: the handler context and the shutdown state.
struct SharedState {
    SharedState(Context& c, net::thread_pool& pool)
        : ctx(c), handlers(pool),
          rates(c.config.limits.max_requests_per_second_per_client, c.config.limits.max_request_burst_per_client) {}
    Context& ctx;
    net::thread_pool& handlers;   // every handler runs here, off the I/O threads, so that its deadline can fire
    RateLimiter rates;                // requests per client address
    std::atomic<std::uint64_t> open{0};
    std::atomic<bool> draining{false};
    std::mutex mutex;
    std::vector<std::weak_ptr<Session>> sessions;
    std::mutex clients_mutex;                                 // a session may end while `mutex` is held
    std::map<net::ip::address, std::uint64_t> per_client;   // open connections by peer address

    void add(const std::shared_ptr<Session>& s);
    void close_idle_sessions();
    std::uint64_t connections_from(const net::ip::address& a);
};

class Session : public std::enable_shared_from_this<Session> {
  public:
    Session(tcp::socket&& socket, SharedState& state);
    ~Session();
    // over_limit: answer 503 at once and close (the connection limit is reached).
    void run(bool over_limit);
    // Shutdown: a connection waiting for its next request is closed now.
    void close_if_idle();

  private:
    void read_header();
    void on_header(beast::error_code ec);
    void read_body();
    void on_body(beast::error_code ec);
    void dispatch_request(bool keep_alive);
    void answer_handler(Response r, bool keep_alive);
    void respond(Response r, bool keep_alive);
    void stream_file(bool keep_alive);
    void on_written(bool keep_alive, beast::error_code ec);
    void close_gracefully();
    void linger();
    std::chrono::steady_clock::duration seconds(double s) const;

    beast::tcp_stream stream_;
    SharedState& state_;
    net::steady_timer deadline_;            // the running handler's (timeouts.handler_seconds)
    bool handler_answered_ = false;         // by the handler or by its deadline, whichever came first
    beast::flat_buffer buffer_;
    std::optional<http::request_parser<http::empty_body>> header_parser_;
    std::optional<http::request_parser<http::string_body>> body_parser_;
    Request req_;
    std::chrono::steady_clock::time_point started_;
    unsigned status_ = 0;
    bool idle_ = true;
    bool peer_loopback_ = true;
    net::ip::address peer_;
    std::shared_ptr<void> message_;         // the response being written
    std::shared_ptr<void> serializer_;
    std::FILE* file_ = nullptr;
    std::uint64_t remaining_ = 0;
    std::vector<char> chunk_;
    std::array<char, 4096> discard_{};
    std::size_t discarded_ = 0;
};

}  // namespace disph::server
