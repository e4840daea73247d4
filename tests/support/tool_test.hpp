// tool_test.hpp - header-only plumbing for the C++ tests of the vsh tool: a temporary folder removed with its contents.
// Include it after any CLI11 header (cmd_render.hpp): it includes cmocka.h, whose fail() macro breaks CLI11's.
#pragma once

#include <algorithm>
#include <cstdarg>
#include <cstddef>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

// cmocka.h declares its functions without C linkage for C++.
extern "C" {
#include <cmocka.h>
}

namespace vsh_test {

// A fresh folder /tmp/vsh_test_<name>_XXXXXX, removed with everything in it.
struct TempDir {
    std::filesystem::path path;
    explicit TempDir(const std::string &name)
    {
        std::string tmpl = "/tmp/vsh_test_" + name + "_XXXXXX";
        const char *p = ::mkdtemp(tmpl.data());
        assert_non_null(p);
        path = p;
    }
    ~TempDir()
    {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
    TempDir(const TempDir &) = delete;
    TempDir &operator=(const TempDir &) = delete;

    std::string file(const std::string &name) const { return (path / name).string(); }
    // How many entries the folder holds.
    size_t entries() const
    {
        return static_cast<size_t>(
            std::distance(std::filesystem::directory_iterator(path), std::filesystem::directory_iterator()));
    }
    // The entries' names, sorted.
    std::vector<std::string> names() const
    {
        std::vector<std::string> out;
        for (const auto &e : std::filesystem::directory_iterator(path))
            out.push_back(e.path().filename().string());
        std::sort(out.begin(), out.end());
        return out;
    }
};

// Runs f with std::cout captured and returns what it printed (echoed to stdout for the log);
// an exception from f is rethrown after std::cout is restored.
template <typename F> std::string captured_stdout(F f)
{
    std::ostringstream captured;
    std::streambuf *old = std::cout.rdbuf(captured.rdbuf());
    try {
        f();
    } catch (...) {
        std::cout.rdbuf(old);
        std::printf("%s", captured.str().c_str());
        throw;
    }
    std::cout.rdbuf(old);
    std::printf("%s", captured.str().c_str());
    return captured.str();
}

} // namespace vsh_test
