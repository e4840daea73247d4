// atomic_file.cpp - temporary name in the target folder, checked writes, fsync and rename on commit, clean-up otherwise (also on any terminating signal).
#include "base/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <mutex>
#include <string>
#include <system_error>
#include <thread>
#include <chrono>

#include <fcntl.h>
#include <limits.h>
#include <sys/stat.h>
#include <unistd.h>

#include "base/error.hpp"
#include "base/sys_io.hpp"

namespace vsh {
namespace {

// The temporary files being written, for the signal handler: fixed slots, so the handler needs
// no allocation and only calls unlink (async-signal-safe).
constexpr int kSlots = 16;
constexpr size_t kPathMax = 4096;
char pending_path[kSlots][kPathMax];
volatile std::sig_atomic_t pending_used[kSlots];
std::mutex slots_mutex;
bool handlers_installed = false;

extern "C" void remove_pending_and_reraise(int sig)
{
    for (int i = 0; i < kSlots; ++i)
        if (pending_used[i])
            ::unlink(pending_path[i]);
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

int register_pending(const std::string &path)
{
    std::lock_guard<std::mutex> lock(slots_mutex);
    if (!handlers_installed) {
        // Only where nobody else handles the signal: a program that set its own keeps it.
        for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGUSR1, SIGUSR2, SIGPIPE, SIGALRM, SIGVTALRM, SIGPROF,
                        SIGXCPU}) {
            struct sigaction old {};
            if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_DFL)
                std::signal(sig, remove_pending_and_reraise);
        }
        // Over `ulimit -f`: the write fails with EFBIG and says so, rather than the process dying.
        struct sigaction old {};
        if (::sigaction(SIGXFSZ, nullptr, &old) == 0 && old.sa_handler == SIG_DFL)
            std::signal(SIGXFSZ, SIG_IGN);
        handlers_installed = true;
    }
    if (path.size() >= kPathMax)
        return -1;
    for (int i = 0; i < kSlots; ++i)
        if (!pending_used[i]) {
            std::memcpy(pending_path[i], path.c_str(), path.size() + 1);
            pending_used[i] = 1;
            return i;
        }
    return -1; // more than kSlots at once: still removed by the destructor, not on a signal
}

void unregister_pending(int slot)
{
    if (slot < 0)
        return;
    std::lock_guard<std::mutex> lock(slots_mutex);
    pending_used[slot] = 0;
}

// fsync of a file by name (one a library wrote); throws Error(subject, ...) on failure.
void sync_file(const std::string &path, const std::string &subject)
{
    const int fd = sys::open(path.c_str(), O_RDONLY);
    if (fd < 0)
        throw Error(subject, "cannot open " + path + " to sync it: " + std::strerror(errno));
    const int r = sys::fsync(fd);
    const int saved = errno;
    ::close(fd);
    if (r != 0)
        throw Error(subject, "fsync of " + path + " failed: " + std::strerror(saved));
}

// The folder's fsync makes the rename durable; it comes after the rename, when the new file is
// already complete under its name, so a failure is a warning: a crash could at worst bring
// back the old, intact file.
void sync_folder(const std::string &path, const std::string &subject)
{
    const int fd = sys::open(path.c_str(), O_RDONLY | O_DIRECTORY);
    int r = fd < 0 ? -1 : sys::fsync(fd);
    const int saved = errno;
    if (fd >= 0)
        ::close(fd);
    if (r != 0 && saved != EINVAL && saved != EBADF) // some file systems cannot sync a folder
        std::fprintf(stderr, "[vsh] warning: %s: written, but the fsync of its folder failed: %s\n", subject.c_str(),
                     std::strerror(saved));
}

// Throws unless `path` is absent or a regular file (lstat: a link is not followed).
void require_replaceable(const std::filesystem::path &path)
{
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0)
        return;
    if (!S_ISREG(st.st_mode))
        throw Error(path.string(), std::string("exists and is not a regular file (") + (S_ISDIR(st.st_mode) ? "a folder"
                                   : S_ISLNK(st.st_mode) ? "a symbolic link" : S_ISFIFO(st.st_mode) ? "a FIFO"
                                   : S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode) ? "a device" : "a special file")
                                       + "); it is not replaced");
}

} // namespace

AtomicFile::AtomicFile(std::filesystem::path final_path) : final_(std::move(final_path))
{
    // Same folder as the target, so the rename never crosses a file system; the extension is kept
    // so writers that choose a format by name see the right one.
    require_replaceable(final_);
    const std::string suffix = ".tmp" + std::to_string(static_cast<long>(::getpid())) + final_.extension().string();
    std::string stem = final_.filename().string();
    // A legal long name must not make the temporary's name too long: the stem is cut short.
    if (1 + stem.size() + suffix.size() > NAME_MAX)
        stem.resize(suffix.size() + 1 < NAME_MAX ? NAME_MAX - 1 - suffix.size() : 0);
    temp_ = final_.parent_path() / ("." + stem + suffix);
    slot_ = register_pending(temp_.string());
}

AtomicFile::~AtomicFile()
{
    if (fd_ >= 0)
        ::close(fd_);
    if (!committed_) {
        std::error_code ignored;
        std::filesystem::remove(temp_, ignored);
    }
    unregister_pending(slot_);
}

void AtomicFile::append(const void *data, size_t size)
{
    if (fd_ < 0) {
        fd_ = sys::open(temp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
        if (fd_ < 0)
            throw Error(final_.string(), "cannot create " + temp_.string() + ": " + std::strerror(errno));
    }
    sys::write_all(fd_, data, size, final_.string(), "write to " + temp_.string() + " failed");
}

void AtomicFile::commit()
{
    // The data reaches the disk before the name does: a crash after the rename never leaves a
    // complete-looking name over incomplete data.
    if (fd_ >= 0) {
        const int fd = fd_;
        fd_ = -1;
        if (sys::fsync(fd) != 0) {
            const int saved = errno;
            ::close(fd);
            throw Error(final_.string(), "fsync of " + temp_.string() + " failed: " + std::strerror(saved));
        }
        if (sys::close(fd) != 0)
            throw Error(final_.string(), "close of " + temp_.string() + " failed: " + std::strerror(errno));
    } else {
        sync_file(temp_.string(), final_.string());
    }
    // Test hook (tests/slab/test_atomic_write.sh): hold the finished temporary file before the
    // rename, so a test can kill the process at the last moment the old output must survive.
    if (const char *pause = std::getenv("VSH_TEST_PAUSE_BEFORE_RENAME")) {
        const long ms = std::strtol(pause, nullptr, 10);
        if (ms > 0)
            std::this_thread::sleep_for(std::chrono::milliseconds(ms));
    }
    require_replaceable(final_); // again: the name may have changed since the constructor looked
    if (sys::rename(temp_.c_str(), final_.c_str()) != 0)
        throw Error(final_.string(), "cannot rename " + temp_.string() + " into place: " + std::strerror(errno));
    committed_ = true;
    unregister_pending(slot_);
    slot_ = -1;
    const std::filesystem::path folder = final_.has_parent_path() ? final_.parent_path() : ".";
    sync_folder(folder.string(), final_.string());
}

void require_distinct_files(const std::vector<std::pair<std::string, std::string>> &flag_paths)
{
    for (size_t i = 0; i < flag_paths.size(); ++i)
        for (size_t j = 0; j < i; ++j) {
            const std::string &a = flag_paths[j].second, &b = flag_paths[i].second;
            if (a.empty() || b.empty())
                continue;
            std::error_code ec, ec_a, ec_b;
            const bool same_inode = std::filesystem::equivalent(a, b, ec); // both exist
            const std::filesystem::path ca = std::filesystem::weakly_canonical(a, ec_a);
            const std::filesystem::path cb = std::filesystem::weakly_canonical(b, ec_b);
            const bool same = (!ec && same_inode) || (!ec_a && !ec_b && ca == cb);
            if (same)
                throw Error(flag_paths[i].first, "'" + b + "' is the same file as " + flag_paths[j].first + " ('" + a
                                                     + "'); give each its own file");
        }
}

void write_file_atomically(const std::filesystem::path &path, const std::string &text)
{
    std::error_code ec;
    if (path.has_parent_path())
        std::filesystem::create_directories(path.parent_path(), ec);
    AtomicFile file(path);
    {
        std::ofstream stream(file.temp_path(), std::ios::trunc);
        if (!stream)
            throw Error(path.string(), "cannot create " + file.temp_path().string());
        stream << text;
        stream.close();
        if (!stream)
            throw Error(path.string(), "write failed (disk full?)");
    }
    file.commit();
}

} // namespace vsh
