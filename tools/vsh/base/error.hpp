// error.hpp - the tool's one exception: the file or option at fault and what is wrong with it.
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>

namespace vsh {

// Thrown anywhere in the tool; main() turns it into "vsh: <subject>: <what>" and exit status 1.
// That is one line whatever the input held: control characters (a newline in a JSON key, a
// file name, a library's message) are written as \n, \r, \t or \xHH.
class Error : public std::runtime_error {
public:
    Error(std::string subject, const std::string &what)
        : std::runtime_error(one_line(what)), subject_(one_line(std::move(subject))) {}

    const std::string &subject() const noexcept { return subject_; }

    static std::string one_line(std::string text)
    {
        std::string out;
        out.reserve(text.size());
        for (char c : text) {
            const unsigned char u = static_cast<unsigned char>(c);
            if (c == '\n') out += "\\n";
            else if (c == '\r') out += "\\r";
            else if (c == '\t') out += "\\t";
            else if (u < 0x20 || u == 0x7F) {
                char hex[8];
                std::snprintf(hex, sizeof hex, "\\x%02X", u);
                out += hex;
            } else {
                out += c;
            }
        }
        return out;
    }

private:
    std::string subject_;
};

} // namespace vsh
