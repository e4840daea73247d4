// startup_limits.hpp - what vsh does before the linked libraries' constructors run, so start-up under a small address-space limit fails with one line.
#pragma once

namespace vsh::startup {

// Runs from the executable's .preinit_array (main.cpp registers it), before any shared
// library's constructor: caps malloc at one arena, makes new threads' default stack small
// (log4cplus, which OpenVDB pulls in through OpenImageIO, starts four threads at load time:
// 4 x 8 MiB of stack and 4 x 64 MiB of malloc arena otherwise), and installs a terminate
// handler that turns an exception thrown by a library's constructor into one error line.
void before_libraries(int argc, char **argv, char **envp);

// Called first thing in main: gives threads started from here on the default stack again.
void entering_main();

} // namespace vsh::startup
