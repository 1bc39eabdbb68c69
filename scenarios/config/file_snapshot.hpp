// A snapshot of configuration files: the texts a first load read, kept so that later loads of the
// same files see the same bytes even if the files change on disk. An optimisation with free
// scenario keys loads each scenario again for every candidate; without the snapshot, editing a
// scenario, model or parameter file while it runs would change the candidates' results.
//
// Usage: on one thread, `FileSnapshotScope record(snapshot, /*record=*/true)` around the first
// loads; later, on any thread, `FileSnapshotScope replay(snapshot)` around each load. Every
// configuration file read on that thread while a scope is alive (config::load_document and so
// every scenario, model, parameter and base file) then goes through the snapshot: recorded on
// first read, or read back. A file that a replayed load reads but the snapshot lacks is read from
// disk. The snapshot is not modified while replaying, so one snapshot serves many threads.
#pragma once

#include <filesystem>
#include <map>
#include <string>

namespace felis::config {

class FileSnapshot {
 public:
  // The recorded text of `file`, or null.
  const std::string* find(const std::filesystem::path& file) const;
  void record(const std::filesystem::path& file, std::string text);
  std::size_t size() const { return texts_.size(); }

 private:
  static std::string key(const std::filesystem::path& file);
  std::map<std::string, std::string> texts_;
};

class FileSnapshotScope {
 public:
  // Records the files read on this thread into `snapshot` until the scope ends.
  FileSnapshotScope(FileSnapshot& snapshot, bool record);
  // Reads back from `snapshot` (files it lacks: from disk) until the scope ends.
  explicit FileSnapshotScope(const FileSnapshot& snapshot);
  ~FileSnapshotScope();
  FileSnapshotScope(const FileSnapshotScope&) = delete;
  FileSnapshotScope& operator=(const FileSnapshotScope&) = delete;

 private:
  const FileSnapshot* previous_read_;
  FileSnapshot* previous_record_;
};

namespace detail {
// The text of `file` from this thread's snapshot scope, or null (then read it from disk and pass
// the text to snapshot_store).
const std::string* snapshot_text(const std::filesystem::path& file);
void snapshot_store(const std::filesystem::path& file, const std::string& text);
}  // namespace detail

}  // namespace felis::config
