// cli_main.hpp - the bench binaries' command-line parse and their one-line error reporting, shared.
#pragma once

#include <exception>
#include <iostream>
#include <new>

#include <CLI/CLI.hpp>

#include "base/error.hpp"

namespace vsh::bench {

// Parses the command line: -1 to go on, else the exit status (0 after --help, 1 after
// "<tool>: command line: ..." on stderr).
inline int parse_command_line(CLI::App &app, int argc, char **argv, const char *tool)
{
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError &e) {
        if (e.get_exit_code() == 0)
            return app.exit(e);
        std::cerr << tool << ": command line: " << e.what() << "\n";
        return 1;
    }
    return -1;
}

// Runs body() (returning the exit status); any exception becomes one line "<tool>: <subject>: <what>", status 1.
template <class Body> int run_guarded(const char *tool, Body body)
{
    try {
        return body();
    } catch (const vsh::Error &e) {
        std::cerr << tool << ": " << e.subject() << ": " << e.what() << "\n";
    } catch (const std::bad_alloc &) {
        std::cerr << tool << ": memory: out of memory\n";
    } catch (const std::exception &e) {
        std::cerr << tool << ": internal error: " << e.what() << "\n";
    }
    return 1;
}

} // namespace vsh::bench
