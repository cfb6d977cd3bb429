#include "session.hpp"

#include "access_log.hpp"

#include "disph/server/problem.hpp"
#include "disph/server/router.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

namespace disph::server {

namespace {

constexpr std::size_t chunk_bytes = 256 * 1024;
constexpr std::size_t linger_bytes = 1 << 20;

std::string lower(std::string s) {
    for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

template <class Message>
void copy_headers(Message& m, const Response& r) {
    for (const auto& [name, value] : r.headers)
        if (lower(name) != "connection") m.set(name, value);
    m.set(http::field::server, "disphd");
}

// What Beast accepts but RFC 9112 does not: an HTTP/1.1 request without Host (§3.2: 400), and a transfer
// coding other than chunked alone (§6.1: 501; Beast would decode the chunks and pass gzip data on as JSON).
template <class Header>
std::optional<Response> framing_error(const Header& h) {
    if (h.version() >= 11 && h.find(http::field::host) == h.end())
        return to_response(problem(400, "bad-request", "Bad request", "an HTTP/1.1 request needs a Host header"));
    for (auto [it, end] = h.equal_range(http::field::transfer_encoding); it != end; ++it) {
        std::string te = lower(std::string(it->value()));
        te.erase(std::remove_if(te.begin(), te.end(), [](char c) { return c == ' ' || c == '\t'; }), te.end());
        if (te != "chunked")
            return to_response(problem(501, "not-implemented", "Transfer coding not implemented",
                                       "only Transfer-Encoding: chunked is understood"));
    }
    return std::nullopt;
}

Response service_unavailable(const std::string& detail) {
    Problem p = problem(503, "service-unavailable", "Service unavailable", detail);
    p.headers = {{"Retry-After", "5"}};
    return to_response(p);
}

Response rate_limited(double rate, double wait) {
    std::ostringstream os;
    os << "this client sends more than " << rate << " requests per second";
    Problem p = problem(429, "rate-limited", "Too many requests", os.str());
    p.headers = {{"Retry-After", std::to_string(static_cast<long>(std::ceil(wait)))}};
    return to_response(p);
}

Response handler_timeout(double limit) {
    std::ostringstream os;
    os << "the server did not finish this request within " << limit
       << " s; it may still take effect (retry a submission with the same Idempotency-Key)";
    Problem p = problem(503, "handler-timeout", "Request took too long", os.str());
    p.headers = {{"Retry-After", "5"}};
    return to_response(p);
}

}  // namespace

void SharedState::add(const std::shared_ptr<Session>& s) {
    std::lock_guard lock(mutex);
    sessions.erase(std::remove_if(sessions.begin(), sessions.end(), [](const auto& w) { return w.expired(); }), sessions.end());
    sessions.push_back(s);
}

std::uint64_t SharedState::connections_from(const net::ip::address& a) {
    std::lock_guard lock(clients_mutex);
    const auto it = per_client.find(a);
    return it == per_client.end() ? 0 : it->second;
}

void SharedState::close_idle_sessions() {
    std::lock_guard lock(mutex);
    for (const auto& w : sessions)
        if (auto s = w.lock()) s->close_if_idle();
}

Session::Session(tcp::socket&& socket, SharedState& state)
    : stream_(std::move(socket)), state_(state), deadline_(stream_.get_executor()) {
    ++state_.open;
    beast::error_code ec;
    const auto ep = stream_.socket().remote_endpoint(ec);
    peer_loopback_ = !ec && ep.address().is_loopback();
    peer_ = ep.address();
    std::lock_guard lock(state_.clients_mutex);
    ++state_.per_client[peer_];
}

Session::~Session() {
    if (file_) std::fclose(file_);
    --state_.open;
    std::lock_guard lock(state_.clients_mutex);
    if (auto it = state_.per_client.find(peer_); it != state_.per_client.end() && --it->second == 0) state_.per_client.erase(it);
}

std::chrono::steady_clock::duration Session::seconds(double s) const {
    return std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(s));
}

void Session::run(bool over_limit) {
    net::dispatch(stream_.get_executor(), [self = shared_from_this(), over_limit] {
        if (over_limit) {
            self->started_ = std::chrono::steady_clock::now();
            self->respond(service_unavailable("the server has reached its connection limit"), false);
            return;
        }
        self->read_header();
    });
}

void Session::close_if_idle() {
    net::post(stream_.get_executor(), [self = shared_from_this()] {
        if (self->idle_) self->stream_.cancel();
    });
}

void Session::read_header() {
    idle_ = true;
    header_parser_.emplace();
    header_parser_->header_limit(8192);
    // Beast checks Content-Length against the parser's body limit (1 MiB by default) while reading the
    // header; the limit is decided here instead (early_response: 413), and again for the body read.
    // (Not boost::none: 1.74 compares the Content-Length with the optional, and every length exceeds none.)
    header_parser_->body_limit(std::numeric_limits<std::uint64_t>::max());
    stream_.expires_after(seconds(state_.ctx.config.timeouts.header_seconds));
    http::async_read_header(stream_, buffer_, *header_parser_,
                            [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_header(ec); });
}

void Session::on_header(beast::error_code ec) {
    idle_ = false;
    if (ec == http::error::end_of_stream || ec == net::error::operation_aborted || ec == beast::error::timeout ||
        ec == net::error::connection_reset || ec == net::error::eof) {
        close_gracefully();
        return;
    }
    started_ = std::chrono::steady_clock::now();
    if (ec) {
        const bool big = ec == http::error::header_limit;
        respond(to_response(problem(big ? 431 : 400, big ? "header-too-large" : "bad-request",
                                    big ? "Request header too large" : "Bad request",
                                    big ? "the request header exceeds 8192 bytes" : "malformed HTTP request: " + ec.message())),
                false);
        return;
    }
    const auto& h = header_parser_->get();
    req_ = Request{};
    req_.method = std::string(h.method_string());
    req_.target = std::string(h.target());
    const std::size_t q = req_.target.find('?');
    req_.path = req_.target.substr(0, q);
    if (q != std::string::npos) req_.query = parse_query(req_.target.substr(q + 1));
    for (const auto& f : h) {
        const std::string name = lower(std::string(f.name_string()));
        auto [it, inserted] = req_.headers.emplace(name, std::string(f.value()));
        if (!inserted) it->second += ", " + std::string(f.value());
    }
    req_.peer_is_loopback = peer_loopback_;
    if (state_.draining) {
        respond(service_unavailable("the server is shutting down"), false);
        return;
    }
    double wait = 0.0;
    const double now = std::chrono::duration<double>(started_.time_since_epoch()).count();
    if (!state_.rates.take(peer_.to_string(), now, wait)) {
        respond(rate_limited(state_.ctx.config.limits.max_requests_per_second_per_client, wait), false);
        return;
    }
    if (auto bad = framing_error(h)) {
        respond(std::move(*bad), false);
        return;
    }
    std::optional<std::uint64_t> length;
    if (const auto cl = header_parser_->content_length()) length = *cl;
    if (auto early = early_response(state_.ctx, req_, length)) {
        respond(std::move(*early), false);
        return;
    }
    if (header_parser_->is_done()) {
        dispatch_request(header_parser_->get().keep_alive());
        return;
    }
    const std::string* expect = req_.header("expect");
    if (expect && lower(*expect) == "100-continue") {
        static const std::string cont = "HTTP/1.1 100 Continue\r\n\r\n";
        stream_.expires_after(seconds(state_.ctx.config.timeouts.write_seconds));
        net::async_write(stream_, net::buffer(cont), [self = shared_from_this()](beast::error_code e, std::size_t) {
            if (e) return self->close_gracefully();
            self->read_body();
        });
        return;
    }
    read_body();
}

void Session::read_body() {
    body_parser_.emplace(std::move(*header_parser_));
    body_parser_->body_limit(body_limit(state_.ctx, req_));
    stream_.expires_after(seconds(state_.ctx.config.timeouts.body_seconds));
    http::async_read(stream_, buffer_, *body_parser_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_body(ec); });
}

void Session::on_body(beast::error_code ec) {
    if (ec == http::error::body_limit) {
        respond(payload_too_large(state_.ctx, req_), false);
        return;
    }
    if (ec == beast::error::timeout || ec == http::error::end_of_stream || ec == net::error::eof ||
        ec == net::error::connection_reset || ec == net::error::operation_aborted) {
        close_gracefully();
        return;
    }
    if (ec) {  // a malformed body (e.g. a chunk size that overflows): answer before closing
        respond(to_response(problem(400, "bad-request", "Bad request", "malformed request body: " + ec.message())), false);
        return;
    }
    const bool keep_alive = body_parser_->get().keep_alive();
    req_.body = body_parser_->release().body();
    body_parser_.reset();
    dispatch_request(keep_alive);
}

// The handler runs in the pool; on the session's strand its answer and its deadline race, and the first one is
// sent. A handler past its deadline cannot be stopped: it finishes in the pool and its answer is dropped, so
// the connection closes after the 503 (no later request may overtake it).
void Session::dispatch_request(bool keep_alive) {
    handler_answered_ = false;
    deadline_.expires_after(seconds(state_.ctx.config.timeouts.handler_seconds));
    deadline_.async_wait([self = shared_from_this()](beast::error_code ec) {
        if (ec || self->handler_answered_) return;
        self->handler_answered_ = true;
        self->respond(handler_timeout(self->state_.ctx.config.timeouts.handler_seconds), false);
    });
    net::post(state_.handlers, [self = shared_from_this(), keep_alive] {
        Response r = handle(self->state_.ctx, self->req_);
        net::post(self->stream_.get_executor(),
                  [self, keep_alive, r = std::move(r)]() mutable { self->answer_handler(std::move(r), keep_alive); });
    });
}

void Session::answer_handler(Response r, bool keep_alive) {
    if (handler_answered_) return;  // the deadline answered
    handler_answered_ = true;
    deadline_.cancel();
    respond(std::move(r), keep_alive);
}

void Session::respond(Response r, bool keep_alive) {
    status_ = r.status;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    state_.ctx.metrics.observe(r.status, elapsed);
    std::cerr << access_line(req_, peer_.to_string(), r.status, r.head ? 0 : r.content_length(), elapsed) + "\n";
    if (state_.draining) keep_alive = false;
    if (const std::string* c = r.get("Connection"); c && lower(*c) == "close") keep_alive = false;
    stream_.expires_after(seconds(state_.ctx.config.timeouts.write_seconds));
    auto done = [self = shared_from_this(), keep_alive](beast::error_code ec, std::size_t) { self->on_written(keep_alive, ec); };
    if (r.head || r.file || r.status == 304) {
        auto res = std::make_shared<http::response<http::empty_body>>();
        res->version(11);
        res->result(r.status);
        copy_headers(*res, r);
        if (r.status != 304) res->content_length(r.content_length());
        res->keep_alive(keep_alive);
        message_ = res;
        if (r.head || r.status == 304) {
            http::async_write(stream_, *res, std::move(done));
            return;
        }
        file_ = std::fopen(r.file->path.c_str(), "rb");
        if (!file_ || fseeko(file_, static_cast<off_t>(r.file->offset), SEEK_SET) != 0) {
            respond(to_response(problem(500, "internal-error", "Internal server error", "cannot read the file")), false);
            return;
        }
        remaining_ = r.file->length;
        auto sr = std::make_shared<http::response_serializer<http::empty_body>>(*res);
        serializer_ = sr;
        http::async_write_header(stream_, *sr, [self = shared_from_this(), keep_alive](beast::error_code ec, std::size_t) {
            if (ec) return self->on_written(keep_alive, ec);
            self->stream_file(keep_alive);
        });
        return;
    }
    auto res = std::make_shared<http::response<http::string_body>>();
    res->version(11);
    res->result(r.status);
    copy_headers(*res, r);
    res->body() = std::move(r.body);
    res->keep_alive(keep_alive);
    res->prepare_payload();
    message_ = res;
    http::async_write(stream_, *res, std::move(done));
}

void Session::stream_file(bool keep_alive) {
    if (remaining_ == 0) return on_written(keep_alive, {});
    chunk_.resize(chunk_bytes);
    const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(remaining_, chunk_bytes));
    const std::size_t n = std::fread(chunk_.data(), 1, want, file_);
    if (n == 0) return on_written(false, net::error::make_error_code(net::error::eof));
    // A fresh timeout per chunk: a slow but live client may take long for a large file (beast#1868).
    stream_.expires_after(seconds(state_.ctx.config.timeouts.write_seconds));
    net::async_write(stream_, net::buffer(chunk_.data(), n),
                     [self = shared_from_this(), keep_alive](beast::error_code ec, std::size_t written) {
                         if (ec) return self->on_written(keep_alive, ec);
                         self->remaining_ -= written;
                         self->stream_file(keep_alive);
                     });
}

void Session::on_written(bool keep_alive, beast::error_code ec) {
    message_.reset();
    serializer_.reset();
    if (file_) {
        std::fclose(file_);
        file_ = nullptr;
    }
    if (ec) {
        beast::error_code ignored;
        stream_.socket().shutdown(tcp::socket::shutdown_both, ignored);
        return;
    }
    if (!keep_alive) return close_gracefully();
    read_header();
}

void Session::close_gracefully() {
    beast::error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
    discarded_ = 0;
    stream_.expires_after(std::chrono::seconds(1));  // once: a client that keeps trickling cannot extend it
    linger();
}

// After our side is shut: read and drop what the client still sends (≤ 1 MiB, ≤ 1 s in all), so that the
// kernel does not reset the connection before the client has read an early answer such as 413.
void Session::linger() {
    stream_.async_read_some(net::buffer(discard_), [self = shared_from_this()](beast::error_code ec, std::size_t n) {
        self->discarded_ += n;
        if (!ec && self->discarded_ < linger_bytes) self->linger();
    });
}

}  // namespace disph::server
