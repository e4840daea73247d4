// json_file.hpp - writing a JSON document through an AtomicFile: a temporary beside the path, renamed when complete.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

namespace vsh::bench {

// Creates the parent folder if needed; throws Error(temporary path, ...) when the write fails.
void write_json_file(const std::filesystem::path &path, const nlohmann::json &document);

} // namespace vsh::bench
