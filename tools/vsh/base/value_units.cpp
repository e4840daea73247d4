// value_units.cpp - recognising Hounsfield units in a header's value-units field or free text.
#include "base/value_units.hpp"

#include <cctype>

namespace vsh {
namespace {

std::string lowered_words(const std::string &s)
{
    std::string out;
    for (unsigned char c : s)
        out += std::isalnum(c) ? char(std::tolower(c)) : ' ';
    return " " + out + " ";
}

} // namespace

bool names_hounsfield(const std::string &units)
{
    std::string t;
    for (unsigned char c : units)
        if (!std::isspace(c) || !t.empty())
            t += char(std::tolower(c));
    while (!t.empty() && std::isspace(static_cast<unsigned char>(t.back())))
        t.pop_back();
    return t == "hu" || t == "hounsfield" || t == "hounsfield units" || t == "hounsfield unit";
}

std::string hounsfield_in_text(const std::string &text)
{
    const std::string w = lowered_words(text);
    return w.find(" hu ") != std::string::npos || w.find(" hounsfield ") != std::string::npos ? "HU" : "";
}

} // namespace vsh
