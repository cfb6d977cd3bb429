// The only translation unit that includes Beast (it is slow to compile).
#include <utility>  // before Asio: Boost 1.74 uses std::exchange without including it

// GCC 12 under -fsanitize=address reports a false -Wmaybe-uninitialized where Beast's basic_parser returns
// boost::none from content_length_unchecked (an empty optional's storage, never read: GCC bug 80635).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#include <sys/socket.h>
#include <sys/time.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <limits>
#include <vector>

#include "disph/client/http.hpp"

namespace disph::client {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace net = boost::asio;
using tcp = net::ip::tcp;

constexpr std::uint64_t small_body_limit = 64u << 20;  // JSON answers and logs; snapshots go through BodySink
constexpr std::uint64_t no_limit = std::numeric_limits<std::uint64_t>::max();

class BeastTransport final : public Transport {
  public:
    BeastTransport(Url url, std::chrono::seconds timeout) : url_(std::move(url)), timeout_(timeout) {}

    Response send(const Request& request) override {
        return download(request, [](const Response&) { return BodySink{}; });
    }

    Response download(const Request& request, const std::function<BodySink(const Response&)>& on_head) override {
        try {
            return exchange(request, on_head);
        } catch (const boost::system::system_error& err) {
            const bool protocol_error = err.code().category() == http::make_error_code(http::error::body_limit).category();
            throw TransportError(describe(err.code()), !protocol_error);
        }
    }

  private:
    std::string describe(const boost::system::error_code& ec) const {
        const bool timed_out = ec == net::error::would_block || ec == net::error::try_again || ec == net::error::timed_out;
        return url_.to_string() + ": " + (timed_out ? "no answer within " + std::to_string(timeout_.count()) + " s"
                                                    : ec.message());
    }

    void set_timeouts(tcp::socket& socket) const {
        timeval tv{};
        tv.tv_sec = static_cast<time_t>(timeout_.count());
        ::setsockopt(socket.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
        ::setsockopt(socket.native_handle(), SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
    }

    static Response head_of(const http::response_header<>& header) {
        Response head;
        head.status = header.result_int();
        for (const auto& field : header) {
            std::string name(field.name_string());
            std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
            head.headers[name] = std::string(field.value());
        }
        return head;
    }

    Response exchange(const Request& request, const std::function<BodySink(const Response&)>& on_head) {
        net::io_context ioc;
        tcp::resolver resolver(ioc);
        beast::tcp_stream stream(ioc);
        stream.connect(resolver.resolve(url_.host, std::to_string(url_.port)));
        set_timeouts(stream.socket());

        http::request<http::string_body> req{http::string_to_verb(request.method), request.target, 11};
        req.set(http::field::host, url_.authority());
        req.set(http::field::user_agent, "disphctl");
        req.set(http::field::connection, "close");
        for (const auto& [name, value] : request.headers) req.set(name, value);
        if (!request.body.empty()) {
            if (!request.headers.contains("Content-Type")) req.set(http::field::content_type, "application/json");
            req.body() = request.body;
        }
        req.prepare_payload();
        http::write(stream, req);

        beast::flat_buffer buffer;
        http::response_parser<http::empty_body> header_parser;
        // Not boost::none: Beast 1.74 compares `len_ > body_limit_`, which is true for an empty optional.
        header_parser.body_limit(no_limit);
        if (request.method == "HEAD") header_parser.skip(true);
        http::read_header(stream, buffer, header_parser);
        Response head = head_of(header_parser.get().base());

        const BodySink sink = on_head(head);
        if (sink.file == nullptr) {
            http::response_parser<http::string_body> parser{std::move(header_parser)};
            parser.body_limit(small_body_limit);
            http::read(stream, buffer, parser);
            head.body = std::move(parser.get().body());
        } else {
            http::response_parser<http::buffer_body> parser{std::move(header_parser)};
            parser.body_limit(no_limit);
            std::vector<char> chunk(256u << 10);
            while (!parser.is_done()) {
                parser.get().body().data = chunk.data();
                parser.get().body().size = chunk.size();
                beast::error_code ec;
                http::read(stream, buffer, parser, ec);
                if (ec && ec != http::error::need_buffer) throw boost::system::system_error(ec);
                sink.file->write(chunk.data(), static_cast<std::streamsize>(chunk.size() - parser.get().body().size));
                if (!*sink.file) throw TransportError("cannot write the downloaded bytes to disk");
            }
        }
        beast::error_code ignored;
        stream.socket().shutdown(tcp::socket::shutdown_both, ignored);
        return head;
    }

    Url url_;
    std::chrono::seconds timeout_;
};

}  // namespace

std::unique_ptr<Transport> make_beast_transport(const Url& url, std::chrono::seconds timeout) {
    return std::make_unique<BeastTransport>(url, timeout);
}

}  // namespace disph::client
