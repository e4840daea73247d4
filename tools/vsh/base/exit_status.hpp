// exit_status.hpp - a command's request to end with a status other than 0 or 1, after its output is written (main.cpp returns it).
#pragma once

namespace vsh {

struct ExitStatus {
    int code = 0;
};

} // namespace vsh
