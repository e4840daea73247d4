// file_order.cpp - natural order of file names, and a folder's files listed in it.
#include "base/file_order.hpp"

#include <algorithm>
#include <cctype>
#include <system_error>

#include "base/error.hpp"

namespace vsh {

bool natural_less(const std::string &a, const std::string &b)
{
    size_t i = 0, j = 0;
    while (i < a.size() && j < b.size()) {
        const bool da = std::isdigit(static_cast<unsigned char>(a[i])) != 0;
        const bool db = std::isdigit(static_cast<unsigned char>(b[j])) != 0;
        if (da && db) {
            size_t ei = i, ej = j;
            while (ei < a.size() && std::isdigit(static_cast<unsigned char>(a[ei])))
                ++ei;
            while (ej < b.size() && std::isdigit(static_cast<unsigned char>(b[ej])))
                ++ej;
            size_t si = i, sj = j; // skip leading zeros, then compare by length and digits
            while (si + 1 < ei && a[si] == '0')
                ++si;
            while (sj + 1 < ej && b[sj] == '0')
                ++sj;
            if (ei - si != ej - sj)
                return ei - si < ej - sj;
            const int c = a.compare(si, ei - si, b, sj, ej - sj);
            if (c != 0)
                return c < 0;
            i = ei;
            j = ej;
        } else {
            if (a[i] != b[j])
                return static_cast<unsigned char>(a[i]) < static_cast<unsigned char>(b[j]);
            ++i;
            ++j;
        }
    }
    if ((a.size() - i) != (b.size() - j))
        return a.size() - i < b.size() - j;
    return a < b; // equal by value ("01" and "1"): fall back to plain order, so the order is total
}

bool natural_name_less(const std::string &a, const std::string &b)
{
    return natural_less(std::filesystem::path(a).filename().string(), std::filesystem::path(b).filename().string());
}

std::vector<std::string> list_folder(const std::string &folder,
                                     const std::function<bool(const std::filesystem::directory_entry &)> &keep)
{
    std::vector<std::string> files;
    std::error_code ec;
    std::filesystem::directory_iterator it(folder, ec), end;
    if (ec)
        throw Error(folder, "cannot list the folder: " + ec.message());
    for (; it != end; it.increment(ec)) {
        if (ec)
            throw Error(folder, "cannot list the folder: " + ec.message());
        const std::string name = it->path().filename().string();
        if (!name.empty() && name[0] != '.' && keep(*it))
            files.push_back(it->path().string());
    }
    std::sort(files.begin(), files.end(), natural_name_less);
    return files;
}

} // namespace vsh
