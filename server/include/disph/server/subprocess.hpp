// Running another program with a deadline: an argv array (no shell, no PATH search), nothing inherited.
#pragma once

#include <string>
#include <vector>

namespace disph::server {

struct ProcessResult {
    enum class Outcome {
        exited,       // exit_status holds its status (128 + N for a signal N)
        timed_out,    // killed with SIGKILL at the deadline
        not_started   // the program could not be executed; error says why
    } outcome = Outcome::not_started;
    int exit_status = -1;
    std::string error;   // the first 4 KiB of its stderr, or why it did not start
};

// Runs argv[0] (an absolute path) with argv and exactly the environment env ("NAME=value"): stdin and stdout
// /dev/null, stderr captured, no other file descriptor of the server (its sockets) inherited. Waits for it
// at most timeout_seconds.
ProcessResult run_process(const std::vector<std::string>& argv, const std::vector<std::string>& env,
                          double timeout_seconds);

}  // namespace disph::server
