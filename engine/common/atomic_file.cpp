#include "engine/common/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "engine/common/temporary_files.hpp"

namespace felis {
namespace {

std::string system_error(const std::string& what, const std::filesystem::path& file, int error) {
  return what + " " + file.string() + ": " + std::strerror(error);
}

// Writes all of `content` to `descriptor` and fsyncs it; "" or the failure, with errno's text.
std::string write_and_sync(int descriptor, const std::string& content,
                           const std::filesystem::path& temporary) {
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(descriptor, content.data() + written, content.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      return system_error("cannot write", temporary, errno);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(descriptor) != 0) return system_error("cannot flush", temporary, errno);
  return "";
}

}  // namespace

std::filesystem::path temporary_sibling_path(const std::filesystem::path& file) {
  static std::atomic<unsigned> counter{0};
  const std::string name = "." + file.stem().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                           std::to_string(counter++) + file.extension().string();
  return file.parent_path() / name;
}

bool is_temporary_sibling(const std::filesystem::path& file) {
  const std::string name = file.filename().string();
  if (file.extension() == ".tmp") return true;
  if (name.empty() || name[0] != '.') return false;
  const std::size_t tag = name.find(".tmp-", 1);
  if (tag == std::string::npos) return false;
  // ".tmp-<pid>-<n>" follows.
  std::size_t i = tag + 5;
  const auto digits = [&] {
    const std::size_t start = i;
    while (i < name.size() && name[i] >= '0' && name[i] <= '9') ++i;
    return i > start;
  };
  if (!digits() || i >= name.size() || name[i] != '-') return false;
  ++i;
  return digits() && (i == name.size() || name[i] == '.');
}

PendingFile::PendingFile(std::filesystem::path target) : target_(std::move(target)) {
  temporary_ = temporary_sibling_path(target_);
  slot_ = temporary_files::track(temporary_.c_str());
}

PendingFile::~PendingFile() {
  if (!committed_) ::unlink(temporary_.c_str());
  temporary_files::untrack(slot_);
}

void PendingFile::set_writer(int pid) { temporary_files::set_writer(slot_, pid); }

void PendingFile::commit() {
  if (std::rename(temporary_.c_str(), target_.c_str()) != 0) {
    const int error = errno;
    ::unlink(temporary_.c_str());
    throw std::runtime_error("cannot rename " + temporary_.string() + " onto " + target_.string() +
                             ": " + std::strerror(error));
  }
  committed_ = true;
  temporary_files::untrack(slot_);
  slot_ = -1;
}

void write_file_atomically(const std::filesystem::path& file, const std::string& content) {
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  PendingFile pending(file);
  const int descriptor =
      ::open(pending.temporary().c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (descriptor < 0) throw std::runtime_error(system_error("cannot create", file, errno));
  std::string failure = write_and_sync(descriptor, content, pending.temporary());
  if (::close(descriptor) != 0 && failure.empty())
    failure = system_error("cannot close", pending.temporary(), errno);
  if (!failure.empty()) throw std::runtime_error(failure);  // ~PendingFile removes the temporary
  pending.commit();
}

void copy_file_atomically(const std::filesystem::path& from, const std::filesystem::path& to) {
  std::ifstream in(from, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + from.string());
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) throw std::runtime_error("cannot read " + from.string());
  write_file_atomically(to, content.str());
}

}  // namespace felis
