// dicom_nesting.cpp - how deep a DICOM file nests its sequences, found without recursion before DCMTK (which recurses per level) reads it.
#include "io/dicom_nesting.hpp"

#include <cerrno>
#include <cstring>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "base/error.hpp"

namespace vsh {
namespace {

constexpr uint32_t undefined_length = 0xFFFFFFFFu;

enum class Syntax { implicit_le, explicit_le, explicit_be };

// A read-only view of the whole file.
class Mapped {
public:
    explicit Mapped(const std::string &path)
    {
        const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
        if (fd < 0)
            throw Error(path, std::string("cannot open: ") + std::strerror(errno));
        struct stat st {};
        if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
            ::close(fd);
            throw Error(path, "not a regular file");
        }
        size_ = size_t(st.st_size);
        if (size_ > 0) {
            void *p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
            if (p == MAP_FAILED) {
                const int saved = errno;
                ::close(fd);
                throw Error(path, std::string("cannot map it to check its nesting: ") + std::strerror(saved));
            }
            data_ = static_cast<const uint8_t *>(p);
        }
        ::close(fd);
    }
    ~Mapped()
    {
        if (data_)
            ::munmap(const_cast<uint8_t *>(data_), size_);
    }
    Mapped(const Mapped &) = delete;
    Mapped &operator=(const Mapped &) = delete;
    const uint8_t *data() const { return data_; }
    size_t size() const { return size_; }

private:
    const uint8_t *data_ = nullptr;
    size_t size_ = 0;
};

uint16_t u16(const uint8_t *p, bool big) { return big ? uint16_t(p[0] << 8 | p[1]) : uint16_t(p[1] << 8 | p[0]); }
uint32_t u32(const uint8_t *p, bool big)
{
    return big ? uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3]
               : uint32_t(p[3]) << 24 | uint32_t(p[2]) << 16 | uint32_t(p[1]) << 8 | p[0];
}

bool long_vr(const uint8_t *vr)
{
    static const char *const kinds[] = {"OB", "OD", "OF", "OL", "OV", "OW", "SQ", "SV", "UC", "UN", "UR", "UT", "UV"};
    for (const char *k : kinds)
        if (vr[0] == k[0] && vr[1] == k[1])
            return true;
    return false;
}

bool is_item_tag(const uint8_t *p, bool big) { return u16(p, big) == 0xFFFE && u16(p + 2, big) == 0xE000; }

// Every nesting level DCMTK could descend needs one item tag (FFFE,E000) in the file, in one
// byte order or the other: a bound that holds however the bytes are meant to be read.
size_t item_tags_from(const uint8_t *d, size_t size, size_t pos)
{
    size_t n = 0;
    for (size_t i = pos; i + 4 <= size; ++i)
        if (is_item_tag(d + i, false) || is_item_tag(d + i, true))
            ++n;
    return n;
}

// Where the data set starts and how it is encoded, from the file meta group; throws for a
// deflated data set, whose nesting cannot be seen without inflating it.
size_t dataset_start(const std::string &path, const uint8_t *d, size_t size, Syntax &syntax)
{
    size_t pos = 0;
    if (size >= 132 && std::memcmp(d + 128, "DICM", 4) == 0)
        pos = 132;
    std::string uid;
    // Group 0002 is always explicit VR little endian.
    while (pos + 8 <= size && u16(d + pos, false) == 0x0002) {
        const bool long_form = long_vr(d + pos + 4);
        const size_t header = long_form ? 12 : 8;
        if (pos + header > size)
            break;
        const uint32_t len = long_form ? u32(d + pos + 8, false) : u16(d + pos + 6, false);
        if (len == undefined_length || len > size - pos - header)
            break;
        if (u16(d + pos + 2, false) == 0x0010)
            uid.assign(reinterpret_cast<const char *>(d + pos + header), len);
        pos += header + len;
    }
    while (!uid.empty() && (uid.back() == '\0' || uid.back() == ' '))
        uid.pop_back();
    if (uid == "1.2.840.10008.1.2.1.99" || uid == "1.2.840.10008.1.2.8.1")
        throw Error(path, "a deflated data set is not read here (its nesting cannot be checked first)");
    if (uid == "1.2.840.10008.1.2")
        syntax = Syntax::implicit_le;
    else if (uid == "1.2.840.10008.1.2.2")
        syntax = Syntax::explicit_be;
    else if (!uid.empty())
        syntax = Syntax::explicit_le;
    else // no meta group: guess as DCMTK does, by whether a VR follows the first tag
        syntax = pos + 6 <= size && std::isupper(d[pos + 4]) && std::isupper(d[pos + 5]) ? Syntax::explicit_le
                                                                                       : Syntax::implicit_le;
    return pos;
}

struct Frame {
    size_t end;     // where a defined length ends; SIZE_MAX for an undefined length
    bool sequence;  // a sequence (else an item of one)
    bool fragments; // a sequence of pixel fragments: its items are bytes, not data sets
    bool implicit;  // contents in implicit VR (an undefined-length UN)
};

} // namespace

void check_dicom_nesting(const std::string &path, size_t limit)
{
    const Mapped file(path);
    const uint8_t *d = file.data();
    const size_t size = file.size();
    Syntax syntax = Syntax::explicit_le;
    size_t pos = dataset_start(path, d, size, syntax);
    const bool big = syntax == Syntax::explicit_be;
    std::vector<Frame> stack;
    size_t depth = 0; // sequences open
    auto too_deep = [&](size_t levels) {
        throw Error(path, "sequences nested " + std::to_string(levels) + " deep, over the limit of "
                              + std::to_string(limit) + " (not read: DCMTK's reader recurses once per level)");
    };
    auto pop = [&] {
        if (stack.back().sequence)
            --depth;
        stack.pop_back();
    };
    // Where the walk cannot follow the bytes any more, the item-tag count bounds what is left.
    auto lost = [&] {
        const size_t rest = item_tags_from(d, size, pos);
        if (depth + rest > limit)
            throw Error(path, "sequences may nest " + std::to_string(depth + rest) + " deep (the bytes cannot be "
                                  "followed past offset " + std::to_string(pos) + "), over the limit of "
                                  + std::to_string(limit));
    };
    while (true) {
        while (!stack.empty() && pos >= stack.back().end)
            pop();
        if (pos + 8 > size)
            return;
        const uint16_t group = u16(d + pos, big), element = u16(d + pos + 2, big);
        if (group == 0xFFFE) {
            const uint32_t len = u32(d + pos + 4, big);
            pos += 8;
            if (element == 0xE000) {
                if (stack.empty() || !stack.back().sequence)
                    return lost();
                if (stack.back().fragments) {
                    if (len == undefined_length || len > size - pos)
                        return lost();
                    pos += len;
                    continue;
                }
                const Frame parent = stack.back();
                stack.push_back({len == undefined_length ? SIZE_MAX : pos + std::min<size_t>(len, size - pos), false,
                                 false, parent.implicit});
            } else if (element == 0xE00D || element == 0xE0DD) {
                // Closes the innermost open item (E00D) or sequence (E0DD) of undefined length.
                const bool want_sequence = element == 0xE0DD;
                while (!stack.empty() && !(stack.back().sequence == want_sequence && stack.back().end == SIZE_MAX))
                    pop();
                if (stack.empty())
                    return lost();
                pop();
            } else {
                return lost();
            }
            continue;
        }
        const bool implicit = stack.empty() ? syntax == Syntax::implicit_le : stack.back().implicit;
        size_t header = 8;
        uint32_t len = 0;
        bool sq = false, un = false, bytes_vr = false;
        if (implicit) {
            len = u32(d + pos + 4, big);
        } else {
            const uint8_t *vr = d + pos + 4;
            if (!std::isupper(vr[0]) || !std::isupper(vr[1]))
                return lost();
            if (long_vr(vr)) {
                header = 12;
                if (pos + 12 > size)
                    return;
                len = u32(d + pos + 8, big);
            } else {
                len = u16(d + pos + 6, big);
            }
            sq = vr[0] == 'S' && vr[1] == 'Q';
            un = vr[0] == 'U' && vr[1] == 'N';
            bytes_vr = vr[0] == 'O';
        }
        pos += header;
        const bool pixel_data = group == 0x7FE0 && element == 0x0010;
        if (len == undefined_length) {
            // An undefined length: a sequence, encapsulated pixel fragments, or a UN read as
            // an implicit-VR sequence.
            const bool fragments = pixel_data || bytes_vr;
            stack.push_back({SIZE_MAX, true, fragments, implicit || un});
            if (!fragments && ++depth > limit)
                too_deep(depth);
            continue;
        }
        if (len > size - pos)
            return lost();
        // A defined length: a sequence when so marked, or (implicit VR, UN) when its value starts
        // with an item tag; over-counting only makes the check stricter.
        if (!pixel_data && (sq || ((implicit || un) && len >= 8 && is_item_tag(d + pos, big)))) {
            stack.push_back({pos + len, true, false, implicit || un});
            if (++depth > limit)
                too_deep(depth);
            continue;
        }
        pos += len;
    }
}

} // namespace vsh
