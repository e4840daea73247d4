// progress.hpp - one progress line per long step, on stderr (stdout keeps only the report).
#pragma once

#include <iostream>
#include <string>

namespace vsh {

inline void progress(const std::string &step) { std::cerr << "[vsh] " << step << std::endl; }

} // namespace vsh
