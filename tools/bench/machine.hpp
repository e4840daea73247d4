// machine.hpp - what the numbers were measured on: CPU (from /proc/cpuinfo), kernel, compiler, date.
#pragma once

#include <string>

namespace vsh::bench {

struct Machine {
    std::string cpu_model;  // /proc/cpuinfo "model name"
    std::string cpu_id;     // "family 25 model 17 stepping 1", vendor
    std::string cpu_flags;  // the SIMD extensions among its flags
    int logical_cpus = 0;   // "processor" entries
    std::string kernel;     // uname -sr
    std::string compiler;   // the compiler of this binary
    std::string date_utc;   // when the run started
};

Machine describe_machine();

} // namespace vsh::bench
