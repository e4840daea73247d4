// stack_io.hpp - volumes from stacks of 2-D slice images (PNG, TIFF, ... through OpenImageIO), and the list of a folder's image files.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "base/file_order.hpp" // natural_less: the order of list_image_files
#include "base/volume.hpp"

namespace vsh {

// The image files of a folder that OpenImageIO can read (by extension), in natural order of
// their names; hidden files are skipped.  Throws Error(folder, ...) when it cannot be listed.
std::vector<std::string> list_image_files(const std::string &folder);

// True when OpenImageIO has a reader for the file's extension.
bool is_image_name(const std::string &path);

// One slice per file (z = position in `files`, which the caller has ordered); a single file
// with several subimages (a multi-page TIFF) gives one slice per subimage.  Every slice must
// have the first one's size and pixel type (uint8, int8, uint16 or int16), one channel or grey
// (equal colour channels; an alpha channel is ignored).  Throws Error(file, ...) naming the
// file at fault.
Volume read_slice_stack(const std::vector<std::string> &files, const std::string &name,
                        const std::array<double, 3> &aspect);

} // namespace vsh
