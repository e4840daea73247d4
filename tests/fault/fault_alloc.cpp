// fault_alloc.cpp - the fault-injection build's operator new: the Nth allocation after main starts counting throws std::bad_alloc.
#include <cstdlib>
#include <new>

namespace vsh::sys {
bool allocation_fails(); // sys_io.cpp, built with VSH_FAULT_INJECTION
}

void *operator new(std::size_t size)
{
    if (vsh::sys::allocation_fails())
        throw std::bad_alloc();
    if (void *p = std::malloc(size ? size : 1))
        return p;
    throw std::bad_alloc();
}

void *operator new[](std::size_t size) { return operator new(size); }
void operator delete(void *p) noexcept { std::free(p); }
void operator delete[](void *p) noexcept { std::free(p); }
void operator delete(void *p, std::size_t) noexcept { std::free(p); }
void operator delete[](void *p, std::size_t) noexcept { std::free(p); }
