// tool_errors.hpp - the tool tests' check of an error line: run a call, catch vsh::Error, compare its "subject: what".
// Include it after any CLI11 header, as tool_test.hpp.
#pragma once

#include <cstdio>
#include <functional>
#include <string>

#include "base/error.hpp"
#include "support/tool_test.hpp"

namespace vsh_test {

// Runs f and returns the Error's "subject: what", printed as the tool would print it
// (empty when nothing is thrown).
inline std::string error_of(const std::function<void()> &f)
{
    try {
        f();
    } catch (const vsh::Error &e) {
        const std::string line = e.subject() + ": " + e.what();
        std::printf("  error line: vsh: %s\n", line.c_str());
        return line;
    }
    return {};
}

// Fails the test unless f throws an Error whose line contains must_contain.
inline void expect_error(const std::function<void()> &f, const std::string &must_contain)
{
    const std::string line = error_of(f);
    if (line.empty() || line.find(must_contain) == std::string::npos) {
        std::printf("  expected an error mentioning '%s', got '%s'\n", must_contain.c_str(), line.c_str());
        fail();
    }
}

} // namespace vsh_test
