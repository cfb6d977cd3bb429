#include "disph/server/config.hpp"

#include "disph/server/config_schema_text.hpp"

#include "disph/scenario/json_schema.hpp"
#include "disph/scenario/scenario.hpp"

#include <fstream>
#include <stdexcept>

namespace disph::server {

namespace {

const JsonSchema& compiled_config_schema() {
    static const JsonSchema schema(nlohmann::json::parse(detail::config_schema_text));
    return schema;
}

template <typename T>
void take(const nlohmann::json& j, const char* key, T& into) {
    if (j.contains(key)) into = j.at(key).get<T>();
}

}  // namespace

const nlohmann::json& config_schema() { return compiled_config_schema().document(); }

void apply_config(Config& c, const nlohmann::json& j) {
    if (auto violations = compiled_config_schema().violations(j); !violations.empty()) {
        for (auto& v : violations)
            if (v.pointer.empty()) v.pointer.push_back('/');  // the document itself
        throw std::runtime_error(one_line_summary(violations));
    }
    take(j, "listen", c.listen);
    if (j.contains("data")) c.data = j.at("data").get<std::string>();
    take(j, "workers", c.workers);
    take(j, "threads_per_job", c.threads_per_job);
    take(j, "io_threads", c.io_threads);
    take(j, "max_attempts", c.max_attempts);
    if (const auto l = j.find("limits"); l != j.end()) {
        take(*l, "max_body_bytes", c.limits.max_body_bytes);
        take(*l, "max_upload_bytes", c.limits.max_upload_bytes);
        take(*l, "max_particles", c.limits.max_particles);
        take(*l, "max_memory_bytes", c.limits.max_memory_bytes);
        take(*l, "max_steps", c.limits.max_steps);
        take(*l, "max_output_bytes_per_job", c.limits.max_output_bytes_per_job);
        take(*l, "max_run_seconds", c.limits.max_run_seconds);
        take(*l, "max_queued", c.limits.max_queued);
        take(*l, "max_connections", c.limits.max_connections);
        take(*l, "max_connections_per_client", c.limits.max_connections_per_client);
        take(*l, "max_requests_per_second_per_client", c.limits.max_requests_per_second_per_client);
        take(*l, "max_request_burst_per_client", c.limits.max_request_burst_per_client);
    }
    if (const auto t = j.find("timeouts"); t != j.end()) {
        take(*t, "header_seconds", c.timeouts.header_seconds);
        take(*t, "body_seconds", c.timeouts.body_seconds);
        take(*t, "write_seconds", c.timeouts.write_seconds);
        take(*t, "shutdown_grace_seconds", c.timeouts.shutdown_grace_seconds);
        take(*t, "handler_seconds", c.timeouts.handler_seconds);
    }
    if (const auto h = j.find("health"); h != j.end()) {
        take(*h, "queue_wait_seconds", c.health.queue_wait_seconds);
        take(*h, "progress_seconds", c.health.progress_seconds);
    }
    if (const auto r = j.find("retention"); r != j.end()) {
        take(*r, "finished_days", c.retention.finished_days);
        take(*r, "check_seconds", c.retention.check_seconds);
    }
    if (const auto p = j.find("previews"); p != j.end()) {
        if (p->contains("python")) c.previews.python = p->at("python").get<std::string>();
        take(*p, "timeout_seconds", c.previews.timeout_seconds);
        take(*p, "max_concurrent", c.previews.max_concurrent);
    }
    if (const auto t = j.find("tokens"); t != j.end())
        for (const auto& e : *t)
            c.tokens.push_back({e.at("name").get<std::string>(), e.at("sha256").get<std::string>(),
                                e.at("scopes").get<std::vector<std::string>>()});
}

void load_config_file(Config& c, const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) throw std::runtime_error(file.string() + ": cannot open");
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded()) throw std::runtime_error(file.string() + ": malformed JSON");
    try {
        apply_config(c, j);
    } catch (const std::exception& e) {
        throw std::runtime_error(file.string() + ": " + e.what());
    }
}

std::pair<std::string, unsigned short> split_host_port(const std::string& listen) {
    const std::size_t colon = listen.rfind(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == listen.size())
        throw std::invalid_argument("--listen wants HOST:PORT, got '" + listen + "'");
    std::string host = listen.substr(0, colon);
    if (host.size() > 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
    const std::string port = listen.substr(colon + 1);
    if (port.find_first_not_of("0123456789") != std::string::npos || port.size() > 5 || std::stoul(port) > 65535)
        throw std::invalid_argument("--listen: bad port '" + port + "'");
    return {host, static_cast<unsigned short>(std::stoul(port))};
}

}  // namespace disph::server
