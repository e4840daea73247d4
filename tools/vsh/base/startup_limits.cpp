// startup_limits.cpp - vsh's start-up before the libraries' constructors: a small malloc/thread footprint and one error line for what they throw.
#include "base/startup_limits.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <new>
#include <system_error>

#include <malloc.h>
#include <pthread.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

namespace vsh::startup {
namespace {

// Stack of the threads libraries start while loading: log4cplus's pool threads only wait on a
// condition variable until the process ends.
constexpr size_t kLoadTimeThreadStack = 512 * 1024;

size_t g_default_stack = 0; // the stack size new threads had before before_libraries; 0: unknown
bool g_in_main = false;

// Writes text to stderr without iostreams (which may not be constructed yet).
void put(const char *text)
{
    size_t left = std::strlen(text);
    while (left > 0) {
        ssize_t n = ::write(STDERR_FILENO, text, left);
        if (n <= 0)
            return;
        text += n;
        left -= static_cast<size_t>(n);
    }
}

[[noreturn]] void on_terminate()
{
    const char *when = g_in_main ? "" : " while the linked libraries were loading, before vsh started";
    try {
        std::exception_ptr current = std::current_exception();
        if (current)
            std::rethrow_exception(current);
    } catch (const std::bad_alloc &) {
        put("vsh: out of memory: an allocation failed");
        put(when);
        put(" (is the address-space limit, ulimit -v, too small?)\n");
        std::_Exit(1);
    } catch (const std::system_error &e) {
        const int code = e.code().value();
        if (e.code().category() == std::generic_category() && (code == EAGAIN || code == ENOMEM)) {
            put("vsh: out of memory: a thread or lock could not be created");
            put(when);
            put(" (");
            put(e.what());
            put("; is the address-space limit, ulimit -v, too small?)\n");
            std::_Exit(1);
        }
        put("vsh: internal error: uncaught std::system_error: ");
        put(e.what());
        put("\n");
    } catch (const std::exception &e) {
        put("vsh: internal error: uncaught exception: ");
        put(e.what());
        put("\n");
    } catch (...) {
        put("vsh: internal error: uncaught exception of unknown type\n");
    }
    if (!g_in_main)
        std::_Exit(1);
    std::abort(); // a bug of ours: keep the core dump and the signal status
}

// OpenImageIO's constructors fill its string table without checking malloc's result: under an
// address-space limit they crash instead of throwing.  Only installed while such a limit is set,
// and only until main.
void on_load_time_crash(int)
{
    static const char text[] = "vsh: out of memory: a linked library crashed while loading, before vsh started "
                               "(OpenImageIO does when an allocation fails; is the address-space limit, ulimit -v, too small?)\n";
    ssize_t ignored = ::write(STDERR_FILENO, text, sizeof text - 1);
    (void)ignored;
    ::_exit(1);
}

bool address_space_limited()
{
    struct rlimit limit;
    return getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY;
}

} // namespace

void before_libraries(int, char **, char **)
{
    std::set_terminate(on_terminate);
    if (address_space_limited())
        ::signal(SIGSEGV, on_load_time_crash);
    // One arena: each thread's first malloc would otherwise reserve 64 MiB of address space
    // (glibc allows 8 per core). Small blocks still come from each thread's tcache, unlocked.
    mallopt(M_ARENA_MAX, 1);
    pthread_attr_t attr;
    if (pthread_getattr_default_np(&attr) == 0) {
        size_t size = 0;
        if (pthread_attr_getstacksize(&attr, &size) == 0 && size > kLoadTimeThreadStack
            && pthread_attr_setstacksize(&attr, kLoadTimeThreadStack) == 0
            && pthread_setattr_default_np(&attr) == 0)
            g_default_stack = size;
        pthread_attr_destroy(&attr);
    }
}

void entering_main()
{
    g_in_main = true;
    if (address_space_limited())
        ::signal(SIGSEGV, SIG_DFL);
    if (g_default_stack == 0)
        return;
    pthread_attr_t attr;
    if (pthread_getattr_default_np(&attr) == 0) {
        if (pthread_attr_setstacksize(&attr, g_default_stack) == 0)
            pthread_setattr_default_np(&attr);
        pthread_attr_destroy(&attr);
    }
}

} // namespace vsh::startup
