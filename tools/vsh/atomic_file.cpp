// atomic_file.cpp - temporary name in the target folder, fsync and rename on commit, clean-up otherwise (also on SIGINT/SIGTERM).
#include "atomic_file.hpp"

#include <cerrno>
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
#include <unistd.h>

#include "error.hpp"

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
        for (int sig : {SIGINT, SIGTERM}) {
            struct sigaction old {};
            if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_DFL)
                std::signal(sig, remove_pending_and_reraise);
        }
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

// fsync of a file or folder by name; throws Error(subject, ...) on failure.
void sync_path(const std::string &path, const std::string &subject, bool folder)
{
    const int fd = ::open(path.c_str(), (folder ? O_RDONLY | O_DIRECTORY : O_RDONLY) | O_CLOEXEC);
    if (fd < 0)
        throw Error(subject, "cannot open " + path + " to sync it: " + std::strerror(errno));
    const int r = ::fsync(fd);
    const int saved = errno;
    ::close(fd);
    if (r != 0 && !(folder && (saved == EINVAL || saved == EBADF))) // some file systems cannot sync a folder
        throw Error(subject, "fsync of " + path + " failed: " + std::strerror(saved));
}

} // namespace

AtomicFile::AtomicFile(std::filesystem::path final_path) : final_(std::move(final_path))
{
    // Same folder as the target, so the rename never crosses a file system; the extension is kept
    // so writers that choose a format by name see the right one.
    std::filesystem::path name = "." + final_.filename().string() + ".tmp"
                               + std::to_string(static_cast<long>(::getpid())) + final_.extension().string();
    temp_ = final_.parent_path() / name;
    slot_ = register_pending(temp_.string());
}

AtomicFile::~AtomicFile()
{
    if (!committed_) {
        std::error_code ignored;
        std::filesystem::remove(temp_, ignored);
    }
    unregister_pending(slot_);
}

void AtomicFile::commit()
{
    // The data reaches the disk before the name does: a crash after the rename never leaves a
    // complete-looking name over incomplete data.
    sync_path(temp_.string(), final_.string(), false);
    // Test hook (tests/slab/test_atomic_write.sh): hold the finished temporary file before the
    // rename, so a test can kill the process at the last moment the old output must survive.
    if (const char *pause = std::getenv("VSH_TEST_PAUSE_BEFORE_RENAME")) {
        const long ms = std::strtol(pause, nullptr, 10);
        if (ms > 0)
            std::this_thread::sleep_for(std::chrono::milliseconds(ms));
    }
    std::error_code ec;
    std::filesystem::rename(temp_, final_, ec);
    if (ec)
        throw Error(final_.string(), "cannot rename " + temp_.string() + " into place: " + ec.message());
    committed_ = true;
    unregister_pending(slot_);
    slot_ = -1;
    const std::filesystem::path folder = final_.has_parent_path() ? final_.parent_path() : ".";
    sync_path(folder.string(), final_.string(), true);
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
