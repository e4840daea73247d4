// atomic_file.hpp - a file written under a temporary name in its own folder and renamed into place when complete.
#pragma once

#include <filesystem>
#include <string>

namespace vsh {

// Until commit() the data lives in temp_path(); the destructor removes it if commit() never ran,
// and so does SIGINT or SIGTERM while it exists (the process then dies of the signal as it would
// have), so a failed or interrupted write never leaves a half-written file under the final name
// nor a stray temporary.  commit() fsyncs the data, renames, then fsyncs the folder.  SIGKILL
// cannot be caught: the old output stays intact and only the hidden temporary may remain.
class AtomicFile {
public:
    explicit AtomicFile(std::filesystem::path final_path);
    ~AtomicFile();
    AtomicFile(const AtomicFile &) = delete;
    AtomicFile &operator=(const AtomicFile &) = delete;

    const std::filesystem::path &temp_path() const { return temp_; }
    const std::filesystem::path &final_path() const { return final_; }

    // Renames the temporary file to the final name; throws Error(final name, ...) on failure.
    void commit();

private:
    std::filesystem::path final_;
    std::filesystem::path temp_;
    bool committed_ = false;
    int slot_ = -1; // in the signal handler's list of temporaries
};

// The whole text written to path through an AtomicFile, path's folder created first; throws Error
// naming path when it cannot be created or written.
void write_file_atomically(const std::filesystem::path &path, const std::string &text);

} // namespace vsh
