// atomic_file.cpp - temporary name in the target folder, rename on commit, clean-up otherwise.
#include "atomic_file.hpp"

#include <system_error>

#include <unistd.h>

#include "error.hpp"

namespace vsh {

AtomicFile::AtomicFile(std::filesystem::path final_path) : final_(std::move(final_path))
{
    // Same folder as the target, so the rename never crosses a file system; the extension is kept
    // so writers that choose a format by name see the right one.
    std::filesystem::path name = "." + final_.filename().string() + ".tmp"
                               + std::to_string(static_cast<long>(::getpid())) + final_.extension().string();
    temp_ = final_.parent_path() / name;
}

AtomicFile::~AtomicFile()
{
    if (!committed_) {
        std::error_code ignored;
        std::filesystem::remove(temp_, ignored);
    }
}

void AtomicFile::commit()
{
    std::error_code ec;
    std::filesystem::rename(temp_, final_, ec);
    if (ec)
        throw Error(final_.string(), "cannot rename " + temp_.string() + " into place: " + ec.message());
    committed_ = true;
}

} // namespace vsh
