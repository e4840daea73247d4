// cacheprof_trace.hpp - where the traced kernels' accesses go: a per-thread sink behind the library's vsh_trace_access hook.
#pragma once

#include <cstdint>

namespace vsh {

// Receives every load and store a traced kernel (volshade/tracemem.h) makes on this thread.
class TraceSink {
public:
    virtual ~TraceSink() = default;
    virtual void access(const void *address, uint32_t bytes, bool is_write) = 0;
};

// While it lives, this thread's traced accesses go to `sink` (the previous sink is restored
// after).  Accesses with no sink installed are counted and otherwise dropped.
class TraceScope {
public:
    explicit TraceScope(TraceSink &sink);
    ~TraceScope();
    TraceScope(const TraceScope &) = delete;
    TraceScope &operator=(const TraceScope &) = delete;

private:
    TraceSink *previous_;
};

// Accesses this thread made while no sink was installed (a bug in the caller if not 0).
uint64_t unrouted_trace_accesses();

} // namespace vsh
