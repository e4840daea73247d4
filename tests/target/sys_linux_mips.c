/* sys_linux_mips.c - o32 Linux system calls, the entry point and memcpy/memset
 * for the freestanding MIPS self-test (run under qemu-user). */
#include "sys.h"

/* o32: number in $v0 (4000 + n), arguments in $a0..$a2, result in $v0, $a3
 * non-zero on error (then $v0 is the errno). */
static long syscall3(long n, long a, long b, long c)
{
    register long v0 __asm__("$2") = n;
    register long a0 __asm__("$4") = a;
    register long a1 __asm__("$5") = b;
    register long a2 __asm__("$6") = c;
    register long a3 __asm__("$7");
    __asm__ volatile("syscall"
                     : "+r"(v0), "=r"(a3)
                     : "r"(a0), "r"(a1), "r"(a2)
                     : "$1", "$3", "$8", "$9", "$10", "$11", "$12", "$13", "$14", "$15", "$24", "$25", "hi", "lo",
                       "memory");
    return a3 != 0 ? -v0 : v0;
}

long sys_write(int fd, const void *buf, size_t n) { return syscall3(4004, fd, (long)buf, (long)n); }
long sys_read(int fd, void *buf, size_t n) { return syscall3(4003, fd, (long)buf, (long)n); }
long sys_open(const char *path, int flags) { return syscall3(4005, (long)path, flags, 0); }
long sys_close(int fd) { return syscall3(4006, fd, 0, 0); }
void sys_exit(int code)
{
    for (;;)
        (void)syscall3(4246, code, 0, 0); /* exit_group */
}

void out_str(const char *s)
{
    size_t n = 0;
    while (s[n] != '\0')
        ++n;
    (void)sys_write(1, s, n);
}

void out_u32(uint32_t v)
{
    char buf[11];
    int i = 10;
    buf[10] = '\0';
    do {
        buf[--i] = (char)('0' + v % 10u);
        v /= 10u;
    } while (v != 0u);
    out_str(buf + i);
}

void out_hex(uint32_t v)
{
    char buf[11];
    int i;
    buf[0] = '0';
    buf[1] = 'x';
    for (i = 0; i < 8; ++i)
        buf[2 + i] = "0123456789abcdef"[(v >> (28 - 4 * i)) & 15u];
    buf[10] = '\0';
    out_str(buf);
}

/* GCC may emit calls to these even in freestanding code. */
void *memcpy(void *dst, const void *src, size_t n);
void *memset(void *dst, int c, size_t n);
void *memcpy(void *dst, const void *src, size_t n)
{
    unsigned char *d = dst;
    const unsigned char *s = src;
    while (n--)
        *d++ = *s++;
    return dst;
}
void *memset(void *dst, int c, size_t n)
{
    unsigned char *d = dst;
    while (n--)
        *d++ = (unsigned char)c;
    return dst;
}

int vsh_selftest_main(long *sp);

/* The kernel starts us with argc at 0($sp) and argv after it. */
__asm__(".text\n"
        ".globl vsh_selftest_start\n"
        ".type vsh_selftest_start, @function\n"
        ".set push\n"
        ".set noreorder\n"
        "vsh_selftest_start:\n"
        "    move $4, $29\n"
        "    addiu $29, $29, -32\n"
        "    jal vsh_selftest_main\n"
        "    nop\n"
        "    move $4, $2\n"
        "    li $2, 4246\n"
        "    syscall\n"
        "1:  b 1b\n"
        "    nop\n"
        ".set pop\n");
