// atomic_file.hpp - a file written under a temporary name in its own folder and renamed into place when complete.
#pragma once

#include <filesystem>

namespace vsh {

// Until commit() the data lives in temp_path(); the destructor removes it if commit() never ran,
// so a failed or interrupted write never leaves a half-written file under the final name.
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
};

} // namespace vsh
