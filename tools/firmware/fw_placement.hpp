// fw_placement.hpp - fwcheck's placement rule: the addresses a placed firmware image reports, checked against port/vsh_placement.h.
#pragma once

#include <string>

#include "fw_console.hpp"

namespace vsh {

// The rule of port/vsh_placement.h on the console's "placement" line: the material table just
// before the tables in set space, and the extent every shade call read and wrote (at least one
// call) inside the window of sets the two leave.  Returns the pass line's summary; throws
// Error(log, ...) naming what broke the rule.
std::string check_placement(const std::string &log, const FwConsole &c);

} // namespace vsh
