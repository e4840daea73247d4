// tool_test.hpp - header-only plumbing for the C++ tests of the vsh tool: a temporary folder removed with its contents.
// Include it after any CLI11 header (cmd_render.hpp): it includes cmocka.h, whose fail() macro breaks CLI11's.
#pragma once

#include <algorithm>
#include <cstdarg>
#include <cstddef>
#include <csetjmp>
#include <cstdlib>
#include <filesystem>
#include <iterator>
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

} // namespace vsh_test
