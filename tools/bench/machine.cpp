// machine.cpp - reading /proc/cpuinfo and uname, formatting the start time.
#include "machine.hpp"

#include <sys/utsname.h>

#include <ctime>
#include <fstream>
#include <set>
#include <sstream>

namespace vsh::bench {
namespace {

std::string trim(const std::string &s)
{
    const size_t b = s.find_first_not_of(" \t");
    const size_t e = s.find_last_not_of(" \t");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

std::string simd_flags(const std::string &flags)
{
    static const std::set<std::string> wanted = {"sse2", "sse4_1", "sse4_2", "avx", "avx2", "fma", "avx512f",
                                                 "avx512bw", "avx512vl", "neon", "asimd", "sve"};
    std::istringstream in(flags);
    std::string f, out;
    while (in >> f)
        if (wanted.count(f))
            out += (out.empty() ? "" : " ") + f;
    return out;
}

} // namespace

Machine describe_machine()
{
    Machine m;
    std::ifstream in("/proc/cpuinfo");
    std::string line, vendor, family, model, stepping, flags;
    while (std::getline(in, line)) {
        const size_t colon = line.find(':');
        if (colon == std::string::npos)
            continue;
        const std::string key = trim(line.substr(0, colon)), value = trim(line.substr(colon + 1));
        if (key == "processor")
            ++m.logical_cpus;
        else if (key == "model name" && m.cpu_model.empty())
            m.cpu_model = value;
        else if (key == "vendor_id" && vendor.empty())
            vendor = value;
        else if (key == "cpu family" && family.empty())
            family = value;
        else if (key == "model" && model.empty())
            model = value;
        else if (key == "stepping" && stepping.empty())
            stepping = value;
        else if ((key == "flags" || key == "Features") && flags.empty())
            flags = value;
    }
    if (m.cpu_model.empty())
        m.cpu_model = "unknown (no model name in /proc/cpuinfo)";
    m.cpu_id = vendor + " family " + family + " model " + model + " stepping " + stepping;
    m.cpu_flags = simd_flags(flags);

    struct utsname u {};
    if (uname(&u) == 0)
        m.kernel = std::string(u.sysname) + " " + u.release + " " + u.machine;
#if defined(__clang__)
    m.compiler = "clang " __clang_version__;
#elif defined(__GNUC__)
    m.compiler = "gcc " __VERSION__;
#else
    m.compiler = "unknown";
#endif
    const std::time_t now = std::time(nullptr);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    m.date_utc = buf;
    return m;
}

} // namespace vsh::bench
