// Write-then-rename output: a reader (or a resumed run) never sees a half-written file, and no
// temporary file stays behind on an error, a SIGTERM or a SIGINT (temporary_files.hpp).
#pragma once

#include <filesystem>
#include <string>

namespace felis {

/// A temporary name beside `file`, unique in this process and across processes, keeping the
/// extension (ffmpeg and gnuplot pick the format from it): "dir/.name.tmp-<pid>-<n>.ext".
std::filesystem::path temporary_sibling_path(const std::filesystem::path& file);

/// Whether `file` is named like a temporary_sibling_path() (or the older "name.tmp"): what a
/// kill -9 may leave behind, never an output.
bool is_temporary_sibling(const std::filesystem::path& file);

/// A file being written under a temporary name beside its target (whose folder must exist).
/// Tracks the temporary for removal on SIGTERM/SIGINT, and removes it on destruction unless
/// commit() has renamed it onto the target.
class PendingFile {
 public:
  explicit PendingFile(std::filesystem::path target);
  ~PendingFile();
  PendingFile(const PendingFile&) = delete;
  PendingFile& operator=(const PendingFile&) = delete;

  const std::filesystem::path& temporary() const { return temporary_; }
  const std::filesystem::path& target() const { return target_; }
  /// A child process writing the temporary (ffmpeg): killed before the file is removed on a signal.
  void set_writer(int pid);
  /// Renames the temporary onto the target (atomic: same folder). Throws std::runtime_error
  /// naming both (and removes the temporary) if the rename fails.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  int slot_ = -1;
  bool committed_ = false;
};

/// Writes `content` to a temporary beside `file` (folder created if needed), fsyncs it and renames
/// it onto `file`. Throws std::runtime_error naming the file on any failure, leaving no temporary.
void write_file_atomically(const std::filesystem::path& file, const std::string& content);

/// Copies `from` onto `to` the same way.
void copy_file_atomically(const std::filesystem::path& from, const std::filesystem::path& to);

}  // namespace felis
