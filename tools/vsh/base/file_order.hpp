// file_order.hpp - the files of a folder in natural order of their names (slice2 before slice10), hidden files skipped.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace vsh {

// a < b in "natural" order: runs of digits compare by value (slice2 < slice10), the rest by character.
bool natural_less(const std::string &a, const std::string &b);

// natural_less of the two paths' file names (the folders are not compared).
bool natural_name_less(const std::string &a, const std::string &b);

// The entries of `folder` whose name does not start with '.' and for which keep(entry) is true,
// as paths, in natural order of their file names.  Throws Error(folder, ...) when it cannot be listed.
std::vector<std::string> list_folder(const std::string &folder,
                                     const std::function<bool(const std::filesystem::directory_entry &)> &keep);

} // namespace vsh
