// shared_data.cpp - where the shared folder is, and the CT head read from it.
#include "io/shared_data.hpp"

#include <cstdlib>
#include <system_error>

#include "base/byte_order.hpp"
#include "base/error.hpp"
#include "io/raw_io.hpp"

namespace vsh {

std::filesystem::path shared_dir(const std::string &explicit_dir)
{
    if (!explicit_dir.empty())
        return explicit_dir;
    if (const char *env = std::getenv("VSH_SHARED_DIR"); env && *env)
        return env;
    return "../shared";
}

std::filesystem::path cthead_path(const std::filesystem::path &shared)
{
    return shared / "data/cthead/cthead_256x256x113_int16be.raw";
}

Volume read_cthead(const std::filesystem::path &file)
{
    return read_raw(file.string(), "cthead", {256, 256, 113}, VSH_SCALAR_S16, ByteOrder::big, {1.0, 1.0, 2.0});
}

Volume read_shared_cthead(const std::string &shared_option)
{
    const std::filesystem::path ct = cthead_path(shared_dir(shared_option));
    std::error_code ec;
    if (!std::filesystem::exists(ct, ec))
        throw Error(ct.string(), "the CT head is not there (set --shared or VSH_SHARED_DIR to the folder holding "
                                 "data/cthead/)");
    return read_cthead(ct);
}

} // namespace vsh
