// text_table.cpp - column widths in characters (UTF-8 aware), padding, the rule under the header.
#include "base/text_table.hpp"

#include <algorithm>
#include <cstdio>

namespace vsh {
namespace {

// Characters, not bytes: UTF-8 continuation bytes do not count (the header has "N·L").
size_t width(const std::string &s)
{
    size_t n = 0;
    for (unsigned char c : s)
        if ((c & 0xC0) != 0x80)
            ++n;
    return n;
}

} // namespace

void TextTable::print(std::ostream &out) const
{
    std::vector<size_t> w(header_.size(), 0);
    auto widen = [&](const std::vector<std::string> &row) {
        for (size_t c = 0; c < row.size() && c < w.size(); ++c)
            w[c] = std::max(w[c], width(row[c]));
    };
    widen(header_);
    for (const auto &row : rows_)
        widen(row);

    auto line = [&](const std::vector<std::string> &row) {
        for (size_t c = 0; c < w.size(); ++c) {
            const std::string cell = c < row.size() ? row[c] : "";
            const std::string pad(w[c] - width(cell), ' ');
            if (c)
                out << " | ";
            out << (c == 0 ? cell + pad : pad + cell);
        }
        out << '\n';
    };
    line(header_);
    for (size_t c = 0; c < w.size(); ++c)
        out << (c ? "-+-" : "") << std::string(w[c], '-');
    out << '\n';
    for (const auto &row : rows_)
        line(row);
}

std::string fixed(double value, int decimals)
{
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
    return buf;
}

} // namespace vsh
