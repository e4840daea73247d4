// value_units.hpp - the units a file's header states for its sample values, and whether they are Hounsfield units.
#pragma once

#include <string>

namespace vsh {

// True when `units` names Hounsfield units: "HU", "Hounsfield" or "Hounsfield units", any
// case, surrounding blanks ignored.
bool names_hounsfield(const std::string &units);

// "HU" when free text (a NIfTI descrip or intent_name) holds the word HU or Hounsfield (any
// case, as a whole word), else "".
std::string hounsfield_in_text(const std::string &text);

} // namespace vsh
