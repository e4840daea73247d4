/* sys.h - the few Linux system calls the MIPS self-test needs (no libc). */
#ifndef VSH_SELFTEST_SYS_H
#define VSH_SELFTEST_SYS_H

#include <stddef.h>
#include <stdint.h>

long sys_write(int fd, const void *buf, size_t n);
long sys_read(int fd, void *buf, size_t n);
long sys_open(const char *path, int flags);
long sys_close(int fd);
void sys_exit(int code);

/* Output helpers on file descriptor 1. */
void out_str(const char *s);
void out_u32(uint32_t v);
void out_hex(uint32_t v);

#endif /* VSH_SELFTEST_SYS_H */
