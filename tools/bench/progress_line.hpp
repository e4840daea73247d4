// progress_line.hpp - one line per long setup step on stderr, so stdout holds only the benchmark report.
#pragma once

#include <iostream>
#include <string>

namespace vsh::bench {

inline void progress_line(const std::string &step) { std::cerr << "[bench] " << step << std::endl; }

} // namespace vsh::bench
