// error.hpp - the tool's one exception: the file or option at fault and what is wrong with it.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace vsh {

// Thrown anywhere in the tool; main() turns it into "vsh: <subject>: <what>" and exit status 1.
class Error : public std::runtime_error {
public:
    Error(std::string subject, const std::string &what)
        : std::runtime_error(what), subject_(std::move(subject)) {}

    const std::string &subject() const noexcept { return subject_; }

private:
    std::string subject_;
};

} // namespace vsh
