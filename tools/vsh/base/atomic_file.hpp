// atomic_file.hpp - a file written under a temporary name in its own folder and renamed into place when complete.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace vsh {

// Until commit() the data lives in temp_path(); the destructor removes it if commit() never ran,
// and so does every catchable signal that ends the process (INT, TERM, HUP, QUIT, USR1, USR2,
// PIPE, ALRM, VTALRM, PROF, XCPU; the process then dies of the signal as it would have) while it
// exists.  SIGXFSZ is ignored instead, so an over-size write fails with EFBIG and is reported.
// A failed or interrupted write never leaves a half-written file under the final name nor a
// stray temporary.  The final name must be absent or a regular file: a device, FIFO, folder or
// symbolic link is never renamed over.  SIGKILL cannot be caught: the old output stays intact
// and only the hidden temporary may remain.
class AtomicFile {
public:
    // Throws Error(final name, ...) when the final name exists and is not a regular file.
    explicit AtomicFile(std::filesystem::path final_path);
    ~AtomicFile();
    AtomicFile(const AtomicFile &) = delete;
    AtomicFile &operator=(const AtomicFile &) = delete;

    const std::filesystem::path &temp_path() const { return temp_; }
    const std::filesystem::path &final_path() const { return final_; }

    // Appends bytes to the temporary (created on the first call); every write is checked and
    // an error throws Error(final name, ... errno text).  Writers that need a path (OpenImageIO,
    // Teem) write temp_path() themselves instead.
    void append(const void *data, size_t size);

    // Syncs the data (fsync and close checked), renames the temporary to the final name, then
    // syncs the folder; throws Error(final name, ...) on failure before the rename.
    void commit();

private:
    std::filesystem::path final_;
    std::filesystem::path temp_;
    int fd_ = -1;
    bool committed_ = false;
    int slot_ = -1; // in the signal handler's list of temporaries
};

// The whole text written to path through an AtomicFile, path's folder created first; throws Error
// naming path when it cannot be created or written.
void write_file_atomically(const std::filesystem::path &path, const std::string &text);

// Throws Error(flag, "is the same file as ...") when two of the (flag, path) pairs name the
// same file (also through different spellings or links); empty paths are skipped.
void require_distinct_files(const std::vector<std::pair<std::string, std::string>> &flag_paths);

} // namespace vsh
