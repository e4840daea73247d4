// sys_io.cpp - open/read/write/fsync/close/rename for the tool, and (built with VSH_FAULT_INJECTION) the Nth call of a kind made to fail.
#include "base/sys_io.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <fcntl.h>
#include <unistd.h>

#include "base/error.hpp"

namespace vsh::sys {

#ifdef VSH_FAULT_INJECTION
namespace fault {

enum Kind { k_open, k_read, k_write, k_fsync, k_rename, k_alloc, k_kinds };
const char *const kind_names[k_kinds] = {"open", "read", "write", "fsync", "rename", "alloc"};
// What the failed call reports: the errno a full or failing disk gives.
const int kind_errno[k_kinds] = {EACCES, EIO, ENOSPC, EIO, EIO, ENOMEM};

unsigned long calls[k_kinds];
int fail_kind = -1;
unsigned long fail_at = 0;
bool allocations_counted = false;
bool configured = false;

void write_counts()
{
    const char *file = std::getenv("VSH_FAULT_COUNTS");
    if (!file)
        return;
    if (FILE *f = std::fopen(file, "w")) {
        for (int k = 0; k < k_kinds; ++k)
            std::fprintf(f, "%s %lu\n", kind_names[k], calls[k]);
        std::fclose(f);
    }
}

void configure()
{
    configured = true;
    std::atexit(write_counts);
    const char *spec = std::getenv("VSH_FAULT");
    if (!spec)
        return;
    const char *colon = std::strchr(spec, ':');
    if (!colon)
        return;
    for (int k = 0; k < k_kinds; ++k)
        if (std::strlen(kind_names[k]) == size_t(colon - spec) && std::strncmp(spec, kind_names[k], size_t(colon - spec)) == 0)
            fail_kind = k;
    fail_at = std::strtoul(colon + 1, nullptr, 10);
}

// True when this call is the one to fail (errno set).
bool inject(Kind kind)
{
    if (!configured)
        configure();
    ++calls[kind];
    if (kind == fail_kind && calls[kind] == fail_at) {
        errno = kind_errno[kind];
        return true;
    }
    return false;
}

} // namespace fault

#define VSH_FAULT_POINT(kind, failed) \
    do {                              \
        if (fault::inject(kind))      \
            return failed;            \
    } while (0)
#else
#define VSH_FAULT_POINT(kind, failed) \
    do {                              \
    } while (0)
#endif

int open(const char *path, int flags, mode_t mode)
{
    VSH_FAULT_POINT(fault::k_open, -1);
    int fd;
    do
        fd = ::open(path, flags | O_CLOEXEC, mode);
    while (fd < 0 && errno == EINTR);
    return fd;
}

ssize_t read(int fd, void *buf, size_t size)
{
    VSH_FAULT_POINT(fault::k_read, -1);
    ssize_t n;
    do
        n = ::read(fd, buf, size);
    while (n < 0 && errno == EINTR);
    return n;
}

ssize_t write(int fd, const void *buf, size_t size)
{
    VSH_FAULT_POINT(fault::k_write, -1);
    ssize_t n;
    do
        n = ::write(fd, buf, size);
    while (n < 0 && errno == EINTR);
    return n;
}

int fsync(int fd)
{
    VSH_FAULT_POINT(fault::k_fsync, -1);
    return ::fsync(fd);
}

int close(int fd) { return ::close(fd); } // not retried on EINTR: Linux has closed the fd anyway

int rename(const char *from, const char *to)
{
    VSH_FAULT_POINT(fault::k_rename, -1);
    return ::rename(from, to);
}

void start_counting_allocations()
{
#ifdef VSH_FAULT_INJECTION
    if (!fault::configured)
        fault::configure();
    fault::allocations_counted = true;
#endif
}

void write_all(int fd, const void *buf, size_t size, const std::string &subject, const std::string &what)
{
    const char *p = static_cast<const char *>(buf);
    while (size > 0) {
        const ssize_t n = write(fd, p, size);
        if (n < 0)
            throw Error(subject, what + ": " + std::strerror(errno));
        if (n == 0)
            throw Error(subject, what + ": the write made no progress");
        p += n;
        size -= size_t(n);
    }
}

void read_all(int fd, void *buf, size_t size, const std::string &subject)
{
    char *p = static_cast<char *>(buf);
    while (size > 0) {
        const ssize_t n = read(fd, p, size);
        if (n < 0)
            throw Error(subject, std::string("read failed: ") + std::strerror(errno));
        if (n == 0)
            throw Error(subject, "truncated: the file ended " + std::to_string(size) + " bytes early");
        p += n;
        size -= size_t(n);
    }
}

#ifdef VSH_FAULT_INJECTION
// Called by the fault build's operator new (fault_alloc.cpp): true when this allocation fails.
bool allocation_fails()
{
    return fault::allocations_counted && fault::inject(fault::k_alloc);
}
#endif

} // namespace vsh::sys
