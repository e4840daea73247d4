// sys_io.hpp - the tool's own file system calls, in one place so a test build can make the Nth call of each kind fail.
#pragma once

#include <cstddef>
#include <string>

#include <sys/types.h>

namespace vsh::sys {

// Thin wrappers over the POSIX calls of the same names (EINTR retried).  In the fault-injection
// build (sys_io.cpp compiled with VSH_FAULT_INJECTION, tests/fault/fault.mk) the environment
// variable VSH_FAULT=KIND:N makes the Nth call of KIND (open, read, write, fsync, rename, alloc)
// fail with an errno; VSH_FAULT_COUNTS=FILE writes how many calls of each kind a run made.
int open(const char *path, int flags, mode_t mode = 0);
ssize_t read(int fd, void *buf, size_t size);
ssize_t write(int fd, const void *buf, size_t size);
int fsync(int fd);
int close(int fd);
int rename(const char *from, const char *to);

// Starts counting allocations (fault build only; allocations before main are never failed).
void start_counting_allocations();

// Writes all of buf or throws Error(subject, "<what>: <strerror>").
void write_all(int fd, const void *buf, size_t size, const std::string &subject, const std::string &what);
// Reads exactly size bytes or throws Error(subject, ...): "truncated" when the file ends first.
void read_all(int fd, void *buf, size_t size, const std::string &subject);

} // namespace vsh::sys
