// crosscheck_process.cpp - posix_spawn with pipes: captured stdout, streamed stderr, kill-and-reap on error.
#include "mips/crosscheck_process.hpp"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "base/error.hpp"

extern char **environ;

namespace vsh {
namespace {

// Owns a file descriptor.
class Fd {
public:
    explicit Fd(int fd = -1) : fd_(fd) {}
    ~Fd() { reset(); }
    Fd(const Fd &) = delete;
    Fd &operator=(const Fd &) = delete;
    Fd(Fd &&o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
    Fd &operator=(Fd &&o) noexcept
    {
        if (this != &o) {
            reset();
            fd_ = o.fd_;
            o.fd_ = -1;
        }
        return *this;
    }
    int get() const { return fd_; }
    void reset()
    {
        if (fd_ >= 0)
            ::close(fd_);
        fd_ = -1;
    }

private:
    int fd_;
};

struct Pipe {
    Fd read, write;
};

Pipe make_pipe()
{
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0)
        throw Error("pipe", std::strerror(errno));
    Pipe p;
    p.read = Fd(fds[0]);
    p.write = Fd(fds[1]);
    return p;
}

class Actions {
public:
    Actions() { posix_spawn_file_actions_init(&a_); }
    ~Actions() { posix_spawn_file_actions_destroy(&a_); }
    Actions(const Actions &) = delete;
    Actions &operator=(const Actions &) = delete;
    posix_spawn_file_actions_t *get() { return &a_; }

private:
    posix_spawn_file_actions_t a_;
};

pid_t spawn(const std::vector<std::string> &argv, Actions &actions)
{
    std::vector<char *> args;
    for (const std::string &a : argv)
        args.push_back(const_cast<char *>(a.c_str()));
    args.push_back(nullptr);
    pid_t pid = 0;
    const int rc = posix_spawnp(&pid, args[0], actions.get(), nullptr, args.data(), environ);
    if (rc != 0)
        throw Error(argv[0], std::string("cannot run: ") + std::strerror(rc));
    return pid;
}

int reap(pid_t pid)
{
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR)
            throw Error("waitpid", std::strerror(errno));
    }
    if (WIFEXITED(status))
        return WEXITSTATUS(status);
    if (WIFSIGNALED(status))
        return 128 + WTERMSIG(status);
    return 255;
}

// Reads fd to its end, handing each chunk to sink.
void drain(int fd, const std::function<void(std::string_view)> &sink)
{
    std::vector<char> buf(1 << 20);
    for (;;) {
        const ssize_t n = ::read(fd, buf.data(), buf.size());
        if (n == 0)
            return;
        if (n < 0) {
            if (errno == EINTR)
                continue;
            throw Error("pipe", std::string("read failed: ") + std::strerror(errno));
        }
        sink(std::string_view(buf.data(), size_t(n)));
    }
}

} // namespace

std::string command_line(const std::vector<std::string> &argv)
{
    std::string s;
    for (const std::string &a : argv) {
        if (!s.empty())
            s += ' ';
        if (a.find_first_of(" \t'\"") != std::string::npos)
            s += "'" + a + "'";
        else
            s += a;
    }
    return s;
}

ProcessResult run_capture(const std::vector<std::string> &argv)
{
    Pipe out = make_pipe();
    Actions actions;
    posix_spawn_file_actions_adddup2(actions.get(), out.write.get(), 1);
    const pid_t pid = spawn(argv, actions);
    out.write.reset();
    ProcessResult r;
    try {
        drain(out.read.get(), [&](std::string_view chunk) { r.out.append(chunk); });
    } catch (...) {
        ::kill(pid, SIGKILL);
        reap(pid);
        throw;
    }
    r.status = reap(pid);
    return r;
}

int run_streaming_stderr(const std::vector<std::string> &argv, const std::filesystem::path &stdout_file,
                         const std::function<void(std::string_view)> &sink)
{
    Pipe err = make_pipe();
    Actions actions;
    posix_spawn_file_actions_addopen(actions.get(), 1, stdout_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(actions.get(), err.write.get(), 2);
    const pid_t pid = spawn(argv, actions);
    err.write.reset();
    try {
        drain(err.read.get(), sink);
    } catch (...) {
        ::kill(pid, SIGKILL);
        reap(pid);
        throw;
    }
    return reap(pid);
}

} // namespace vsh
