// crosscheck_process.hpp - running the cross tools and qemu: argv in, exit status and output back.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace vsh {

// Exit code, or 128 + the signal that ended the process.
struct ProcessResult {
    int status = 0;
    std::string out;
};

// Runs argv (argv[0] looked up on PATH) with stdout captured; stderr is the tool's own.
// Throws Error if the program cannot be started.
ProcessResult run_capture(const std::vector<std::string> &argv);

// Runs argv with stdout written to stdout_file and stderr fed, as it comes, to sink.  If sink
// throws, the process is killed and reaped and the exception passes on.  Returns the exit status.
int run_streaming_stderr(const std::vector<std::string> &argv, const std::filesystem::path &stdout_file,
                         const std::function<void(std::string_view)> &sink);

// "a b 'c d'": argv as one line for messages.
std::string command_line(const std::vector<std::string> &argv);

} // namespace vsh
