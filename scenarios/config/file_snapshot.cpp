#include "scenarios/config/file_snapshot.hpp"

namespace felis::config {
namespace {

// This thread's scope: the snapshot read from (record and replay) and the one recorded into.
thread_local const FileSnapshot* active_read = nullptr;
thread_local FileSnapshot* active_record = nullptr;

}  // namespace

std::string FileSnapshot::key(const std::filesystem::path& file) {
  // Absolute and normalised, so that "configs/../configs/walk.yaml" and a later working-directory
  // independent spelling of the same path meet (the loaders build paths the same way each time).
  return std::filesystem::absolute(file).lexically_normal().string();
}

const std::string* FileSnapshot::find(const std::filesystem::path& file) const {
  const auto it = texts_.find(key(file));
  return it == texts_.end() ? nullptr : &it->second;
}

void FileSnapshot::record(const std::filesystem::path& file, std::string text) {
  texts_.emplace(key(file), std::move(text));
}

FileSnapshotScope::FileSnapshotScope(FileSnapshot& snapshot, bool record)
    : previous_read_(active_read), previous_record_(active_record) {
  active_read = &snapshot;
  active_record = record ? &snapshot : nullptr;
}

FileSnapshotScope::FileSnapshotScope(const FileSnapshot& snapshot)
    : previous_read_(active_read), previous_record_(active_record) {
  active_read = &snapshot;
  active_record = nullptr;
}

FileSnapshotScope::~FileSnapshotScope() {
  active_read = previous_read_;
  active_record = previous_record_;
}

namespace detail {

const std::string* snapshot_text(const std::filesystem::path& file) {
  return active_read ? active_read->find(file) : nullptr;
}

void snapshot_store(const std::filesystem::path& file, const std::string& text) {
  if (active_record) active_record->record(file, text);
}

}  // namespace detail
}  // namespace felis::config
