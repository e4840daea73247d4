// qemu_run.cpp - link-map parsing, -dfilter lists, runner reports and the thread pool behind the qemu traces.
#include "mips/qemu_run.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include "base/error.hpp"

namespace vsh {
namespace {

std::string hex(uint64_t v)
{
    char b[24];
    std::snprintf(b, sizeof b, "0x%llx", static_cast<unsigned long long>(v));
    return b;
}

} // namespace

// " .text          0x00402390      0x230 build/r3000-be/libvolshade.a(kernel_quarter.o)"
TextRanges read_text_ranges(const std::filesystem::path &map, const std::string &make_target)
{
    std::ifstream in(map);
    if (!in)
        throw Error(map.string(), "cannot read the runner's link map (run `" + make_target + "`)");
    TextRanges out;
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind(" .text", 0) != 0 || (line.size() > 6 && line[6] != ' '))
            continue;
        std::istringstream f(line);
        std::string section, addr, size, object;
        if (!(f >> section >> addr >> size >> object) || addr.rfind("0x", 0) != 0)
            continue;
        const uint64_t a = std::stoull(addr, nullptr, 16), s = std::stoull(size, nullptr, 16);
        if (s == 0)
            continue;
        if (const size_t open = object.find('('); open != std::string::npos && object.back() == ')')
            object = object.substr(open + 1, object.size() - open - 2);
        else
            object = std::filesystem::path(object).filename().string();
        out[object] = {a, s};
    }
    return out;
}

std::string dfilter_of(const TextRanges &ranges, const std::vector<std::string> &objects,
                       const std::filesystem::path &runner)
{
    std::string list;
    for (const std::string &o : objects) {
        const auto it = ranges.find(o);
        if (it == ranges.end())
            throw Error(o, "not in the runner's link map (" + runner.string() + ".map)");
        list += (list.empty() ? "" : ",") + hex(it->second.first) + "+" + hex(it->second.second);
    }
    return list;
}

RunnerReport read_runner_report(const std::filesystem::path &stdout_file)
{
    RunnerReport report;
    std::ifstream in(stdout_file);
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream f(line);
        std::string tag, key, value;
        if (!(f >> tag >> key) || tag != "xc")
            continue;
        std::getline(f, value);
        value.erase(0, value.find_first_not_of(' '));
        if (key == "error")
            report.error = value;
        else
            report.values[key] = value;
    }
    return report;
}

void run_in_parallel(size_t count, int jobs, const std::function<void(size_t)> &job)
{
    std::atomic<size_t> next{0};
    const int n = std::max(1, std::min<int>(jobs, int(count)));
    std::vector<std::thread> pool;
    for (int t = 0; t < n; ++t)
        pool.emplace_back([&] {
            for (size_t i; (i = next.fetch_add(1)) < count;)
                job(i);
        });
    for (std::thread &t : pool)
        t.join();
}

} // namespace vsh
