#include "disph/server/subprocess.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <optional>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

namespace disph::server {

namespace {

constexpr std::size_t max_error_bytes = 4096;

std::vector<char*> c_strings(const std::vector<std::string>& v) {
    std::vector<char*> out;
    for (const auto& s : v) out.push_back(const_cast<char*>(s.c_str()));
    out.push_back(nullptr);
    return out;
}

// Closes a descriptor once, however the function leaves.
struct Fd {
    int fd = -1;
    ~Fd() { reset(); }
    void reset() {
        if (fd >= 0) ::close(fd);
        fd = -1;
    }
};

// The spawn attributes: stdin and stdout from /dev/null, stderr into the pipe, every other descriptor closed.
struct SpawnActions {
    posix_spawn_file_actions_t actions;
    explicit SpawnActions(int stderr_fd) {
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
        posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
        posix_spawn_file_actions_adddup2(&actions, stderr_fd, 2);
        posix_spawn_file_actions_addclosefrom_np(&actions, 3);
    }
    ~SpawnActions() { posix_spawn_file_actions_destroy(&actions); }
    SpawnActions(const SpawnActions&) = delete;
    SpawnActions& operator=(const SpawnActions&) = delete;
};

using Clock = std::chrono::steady_clock;

int decoded(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status); }

// Appends what the child writes to fd (up to max_error_bytes) until it closes it or the deadline passes.
void read_until_closed(int fd, Clock::time_point deadline, std::string& into) {
    for (;;) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
        if (left <= 0) return;
        pollfd p{fd, POLLIN, 0};
        const int ready = ::poll(&p, 1, static_cast<int>(left));
        if (ready < 0 && errno != EINTR) return;
        if (ready <= 0) continue;
        char buffer[1024];
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return;
        const std::size_t room = max_error_bytes - std::min(max_error_bytes, into.size());
        into.append(buffer, std::min(static_cast<std::size_t>(n), room));
    }
}

// The child's decoded exit status once it has exited, or nullopt when it still runs at the deadline.
std::optional<int> reap_by(pid_t pid, Clock::time_point deadline) {
    for (;;) {
        int status = 0;
        const pid_t done = ::waitpid(pid, &status, WNOHANG);
        if (done == pid) return decoded(status);
        if (done < 0 && errno != EINTR) return -1;
        if (Clock::now() >= deadline) return std::nullopt;
        ::usleep(10'000);
    }
}

}  // namespace

ProcessResult run_process(const std::vector<std::string>& argv, const std::vector<std::string>& env,
                          double timeout_seconds) {
    ProcessResult result;
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) {
        result.error = std::string("pipe: ") + std::strerror(errno);
        return result;
    }
    Fd read_end{fds[0]}, write_end{fds[1]};
    pid_t pid = 0;
    {
        SpawnActions actions(write_end.fd);
        auto args = c_strings(argv), environment = c_strings(env);
        if (const int err = ::posix_spawn(&pid, argv.at(0).c_str(), &actions.actions, nullptr, args.data(), environment.data())) {
            result.error = argv[0] + ": " + std::strerror(err);
            return result;
        }
    }
    write_end.reset();

    const auto deadline =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_seconds));
    read_until_closed(read_end.fd, deadline, result.error);
    if (const auto status = reap_by(pid, deadline)) {
        result.outcome = ProcessResult::Outcome::exited;
        result.exit_status = *status;
        return result;
    }
    ::kill(pid, SIGKILL);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    result.outcome = ProcessResult::Outcome::timed_out;
    return result;
}

}  // namespace disph::server
