// Names for write-then-rename output, so a crash never leaves a half-written file in place.
#pragma once

#include <string>

namespace felis::render {

// A temporary name in the same directory as `path`, keeping its extension (tools such as ffmpeg
// pick the format from it): "dir/.name.tmp-<pid>-<n>.ext".
std::string temporary_sibling_path(const std::string& path);

// Renames `from` to `to` (same directory, so atomic); throws std::runtime_error on failure.
void commit_file(const std::string& from, const std::string& to);

}  // namespace felis::render
