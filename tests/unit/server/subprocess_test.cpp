// run_process: an argv array and an exact environment, stderr captured, no descriptor of the server inherited,
// killed at its deadline.
#include "disph/server/subprocess.hpp"

#include <catch2/catch.hpp>

#include <chrono>

#include <fcntl.h>
#include <unistd.h>

using namespace disph::server;

TEST_CASE("A child gets its argv and environment as given and none of the server's descriptors", "[server][process]") {
    const int leaked = ::fcntl(0, F_DUPFD, 100);   // like a socket of the server, without close-on-exec
    REQUIRE(leaked >= 100);
    const std::string probe = "/proc/self/fd/" + std::to_string(leaked);
    const auto r = run_process({"/bin/sh", "-c",
                                "printf '%s|%s|%s|' \"$1\" \"$GREETING\" \"$HOME\" >&2; "
                                "if [ -e " + probe + " ]; then echo inherited >&2; else echo closed >&2; fi",
                                "sh", "a b; $(touch x)"},
                               {"GREETING=hello"}, 10);
    ::close(leaked);
    REQUIRE(r.outcome == ProcessResult::Outcome::exited);
    CHECK(r.exit_status == 0);
    CHECK(r.error == "a b; $(touch x)|hello||closed\n");   // the argument is not run by a shell
}

TEST_CASE("Exit statuses, a program that does not exist, and the deadline", "[server][process]") {
    auto r = run_process({"/bin/sh", "-c", "exit 7"}, {}, 10);
    CHECK((r.outcome == ProcessResult::Outcome::exited && r.exit_status == 7));
    r = run_process({"/nonexistent/program"}, {}, 10);
    CHECK(r.outcome == ProcessResult::Outcome::not_started);
    CHECK(r.error == "/nonexistent/program: No such file or directory");
    const auto t0 = std::chrono::steady_clock::now();
    r = run_process({"/bin/sh", "-c", "exec sleep 30"}, {}, 0.2);
    CHECK(r.outcome == ProcessResult::Outcome::timed_out);
    CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(5));
    // A child that closes stderr but keeps running is still stopped at the deadline.
    r = run_process({"/bin/sh", "-c", "exec 2>&-; exec sleep 30"}, {}, 0.2);
    CHECK(r.outcome == ProcessResult::Outcome::timed_out);
    r = run_process({"/bin/sh", "-c", "yes error >&2"}, {}, 0.5);
    CHECK(r.error.size() == 4096);
}
