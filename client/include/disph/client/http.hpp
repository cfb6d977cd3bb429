// HTTP messages as plain values and the Transport interface that sends them (Beast in beast_transport.cpp,
// fakes in the unit tests).
#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "disph/client/url.hpp"

namespace disph::client {

struct Request {
    std::string method = "GET";
    std::string target;                         // path and query as sent, e.g. "/v1/jobs?limit=5"
    std::map<std::string, std::string> headers;  // Authorization, Range, If-Range, Idempotency-Key, ...
    std::string body;                           // sent with Content-Type application/json unless headers set one
};

struct Response {
    unsigned status = 0;
    std::map<std::string, std::string> headers;  // names in lower case
    std::string body;

    // Header value by case-insensitive name, or nullopt.
    std::optional<std::string> header(std::string_view name) const;
};

// The connection failed, was refused, timed out or closed in the middle of a message (retryable),
// or the answer was not valid HTTP (not retryable).
class TransportError : public std::runtime_error {
  public:
    explicit TransportError(const std::string& what, bool retryable = true)
        : std::runtime_error(what), retryable_(retryable) {}
    bool retryable() const { return retryable_; }

  private:
    bool retryable_;
};

// Where a download writes its body once the response head has been seen.
struct BodySink {
    std::ostream* file = nullptr;  // null: keep the body in Response::body (errors, small answers)
};

class Transport {
  public:
    virtual ~Transport() = default;
    // Sends one request and reads the whole response.
    virtual Response send(const Request& request) = 0;
    // Sends one request; after the head arrives, on_head chooses where the body goes.
    virtual Response download(const Request& request, const std::function<BodySink(const Response& head)>& on_head) = 0;
};

// The real transport: one TCP connection per request, receive/send timeouts on the socket.
std::unique_ptr<Transport> make_beast_transport(const Url& url, std::chrono::seconds timeout);

}  // namespace disph::client
