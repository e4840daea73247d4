// shared_data.hpp - the shared folder beside the clone (../shared) and the CT head of the paper's fig. 6 in it.
#pragma once

#include <filesystem>
#include <string>

#include "base/volume.hpp"

namespace vsh {

// The shared folder: explicit_dir if given, else $VSH_SHARED_DIR, else ../shared.
std::filesystem::path shared_dir(const std::string &explicit_dir);

// The CT head inside the shared folder, and reading it (s16 big-endian, 256x256x113, 1:1:2).
std::filesystem::path cthead_path(const std::filesystem::path &shared);
Volume read_cthead(const std::filesystem::path &file);

// The CT head of the shared folder named by shared_option (as shared_dir takes it); throws
// Error naming the file and how to point at the folder when it is not there.
Volume read_shared_cthead(const std::string &shared_option);

} // namespace vsh
