// dicom_nesting.hpp - refuses a DICOM file whose sequences nest deeper than DCMTK's recursive reader can safely go.
#pragma once

#include <cstddef>
#include <string>

namespace vsh {

// Deep enough for any real data set (structured reports nest some tens of levels), far below
// the ~4,000 levels where DCMTK's DcmItem::read runs out of an 8 MiB stack.
constexpr size_t dicom_max_nesting = 128;

// Walks the file's elements without recursion (explicit or implicit VR, either byte order,
// defined and undefined lengths) and throws Error(path, ...) when sequences nest deeper than
// `limit`, or, where the bytes cannot be followed, when the item tags left could nest deeper;
// also for a deflated data set.  Says nothing about anything else DCMTK will check.
void check_dicom_nesting(const std::string &path, size_t limit = dicom_max_nesting);

} // namespace vsh
