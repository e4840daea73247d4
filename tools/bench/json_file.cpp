// json_file.cpp - one indented JSON document written atomically (results.json of both bench binaries).
#include "json_file.hpp"

#include <fstream>
#include <system_error>

#include "base/atomic_file.hpp"
#include "base/error.hpp"

namespace vsh::bench {

void write_json_file(const std::filesystem::path &path, const nlohmann::json &document)
{
    std::error_code ec;
    if (!path.parent_path().empty())
        std::filesystem::create_directories(path.parent_path(), ec);
    AtomicFile file(path);
    {
        std::ofstream out(file.temp_path());
        out << document.dump(2) << "\n";
        out.close();
        if (!out)
            throw Error(file.temp_path().string(), "cannot write the results");
    }
    file.commit();
}

} // namespace vsh::bench
