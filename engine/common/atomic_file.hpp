// Write-then-rename text output: a reader (or a resumed run) never sees a half-written file.
#pragma once

#include <filesystem>
#include <string>

namespace felis {

// Writes `content` to `file.tmp` in the same folder (created if needed), fsyncs it and renames it
// onto `file`. Throws std::runtime_error naming the file on any failure.
void write_file_atomically(const std::filesystem::path& file, const std::string& content);

}  // namespace felis
