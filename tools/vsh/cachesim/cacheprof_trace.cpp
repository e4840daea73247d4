// cacheprof_trace.cpp - the tool's one definition of vsh_trace_access, forwarding to the current thread's TraceSink.
#include "cachesim/cacheprof_trace.hpp"

extern "C" {
#include "vsh_instrument/tracemem.h"
}

namespace vsh {
namespace {

thread_local TraceSink *current_sink = nullptr;
thread_local uint64_t unrouted = 0;

} // namespace

TraceScope::TraceScope(TraceSink &sink) : previous_(current_sink) { current_sink = &sink; }

TraceScope::~TraceScope() { current_sink = previous_; }

uint64_t unrouted_trace_accesses() { return unrouted; }

} // namespace vsh

extern "C" void vsh_trace_access(const void *address, uint32_t bytes, uint32_t is_write)
{
    if (vsh::current_sink)
        vsh::current_sink->access(address, bytes, is_write != 0);
    else
        ++vsh::unrouted;
}
