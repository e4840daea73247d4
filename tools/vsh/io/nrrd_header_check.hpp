// nrrd_header_check.hpp - the checks a NRRD header must pass before Teem reads it.
#pragma once

#include <cstddef>
#include <string>

namespace vsh {

// Bounds on the header Teem is given: longer headers are refused, not read.
constexpr size_t nrrd_header_max_bytes = size_t(1) << 18;
constexpr size_t nrrd_header_max_lines = 4096;
// A longer line (comments included) is refused: Teem 1.12's error messages are formatted into a
// fixed buffer of 1 KiB (biff), which a long header line in a message overflows.
constexpr size_t nrrd_header_max_line = 768;

// Splits the header into lines as Teem does (\n, \r\n, \r; text up to a NUL), within the
// bounds above, and throws Error(path, ...) when: the first line is not an NRRD magic; any
// "sizes" line (whatever its spacing or case) is not whole numbers, overflows 64 bits or is over
// max_voxels(); a "data file" is a list, standard input, or exists and is not a regular file.
void check_nrrd_header(const std::string &path);

} // namespace vsh
