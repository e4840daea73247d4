// raw_slab_reader.cpp - pread of slice ranges from a raw volume file, byte-swapped to native order.
#include "io/raw_slab_reader.hpp"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "base/error.hpp"

namespace vsh {

RawSlabReader::RawSlabReader(std::string path, const std::array<uint32_t, 3> &dims, vsh_scalar type, ByteOrder order)
    : path_(std::move(path)), dims_(dims), type_(type), order_(order)
{
    if (dims[0] == 0 || dims[1] == 0 || dims[2] == 0)
        throw Error(path_, "a dimension is 0");
    sample_bytes_ = type == VSH_SCALAR_U16 || type == VSH_SCALAR_S16 ? 2 : 1;
    slice_bytes_ = static_cast<size_t>(dims[0]) * dims[1] * sample_bytes_;
    fd_ = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0)
        throw Error(path_, std::string("cannot open: ") + std::strerror(errno));
    struct stat st {};
    if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd_);
        throw Error(path_, "not a regular file");
    }
    const unsigned long long want = static_cast<unsigned long long>(slice_bytes_) * dims[2];
    if (static_cast<unsigned long long>(st.st_size) != want) {
        ::close(fd_);
        throw Error(path_, "holds " + std::to_string(st.st_size) + " bytes, but " + std::to_string(dims[0]) + "x"
                               + std::to_string(dims[1]) + "x" + std::to_string(dims[2]) + " samples of "
                               + std::to_string(sample_bytes_) + " bytes need " + std::to_string(want));
    }
}

RawSlabReader::~RawSlabReader()
{
    if (fd_ >= 0)
        ::close(fd_);
}

void RawSlabReader::read(uint32_t z0, uint32_t z1, std::vector<uint8_t> &out) const
{
    if (z0 >= z1 || z1 > dims_[2])
        throw Error(path_, "internal: slices " + std::to_string(z0) + " .. " + std::to_string(z1) + " of "
                               + std::to_string(dims_[2]));
    const size_t bytes = slice_bytes_ * (z1 - z0);
    out.resize(bytes);
    size_t done = 0;
    const off_t base = static_cast<off_t>(slice_bytes_) * z0;
    while (done < bytes) {
        const ssize_t n = ::pread(fd_, out.data() + done, bytes - done, base + static_cast<off_t>(done));
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            throw Error(path_, "read of slices " + std::to_string(z0) + " .. " + std::to_string(z1 - 1) + " failed: "
                                   + (n < 0 ? std::strerror(errno) : "the file got shorter"));
        done += static_cast<size_t>(n);
    }
    if (sample_bytes_ == 2 && order_ != native_byte_order())
        for (size_t i = 0; i + 1 < bytes; i += 2)
            std::swap(out[i], out[i + 1]);
}

} // namespace vsh
