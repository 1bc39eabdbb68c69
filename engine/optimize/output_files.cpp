#include "engine/optimize/output_files.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numeric>
#include <stdexcept>

namespace felis::optimize {

namespace {

[[noreturn]] void fail(const std::string& what, const std::filesystem::path& file) {
  throw std::runtime_error(what + " " + file.string() + ": " + std::strerror(errno));
}

}  // namespace

void write_file_atomically(const std::filesystem::path& file, const std::string& content) {
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
  const std::filesystem::path temporary = file.string() + ".tmp";
  const int descriptor = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (descriptor < 0) fail("cannot create", temporary);
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(descriptor, content.data() + written, content.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      ::close(descriptor);
      fail("cannot write", temporary);
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(descriptor) != 0 || ::close(descriptor) != 0) fail("cannot flush", temporary);
  if (std::rename(temporary.c_str(), file.c_str()) != 0) fail("cannot rename onto", file);
}

std::string generation_file_name(unsigned generation) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "gen_%04u.csv", generation);
  return buffer;
}

std::string format_number(double value) {
  // The shortest %.{15,16,17}g that reads back exactly: exact and still readable.
  char buffer[40];
  for (int precision = 15; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

std::string format_population_csv(const std::vector<std::string>& names,
                                  const std::vector<std::vector<double>>& x,
                                  const std::vector<std::array<double, 2>>& f,
                                  const std::vector<std::size_t>& rank,
                                  const std::vector<std::size_t>& rows) {
  std::vector<std::size_t> order = rows;
  if (order.empty()) {
    order.resize(x.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
  }
  std::string csv = "index";
  for (const std::string& name : names) csv += "," + name;
  csv += ",F1,F2,rank\n";
  for (std::size_t i : order) {
    csv += std::to_string(i);
    for (double value : x[i]) csv += "," + format_number(value);
    csv += "," + format_number(f[i][0]) + "," + format_number(f[i][1]) + "," +
           std::to_string(rank[i]) + "\n";
  }
  return csv;
}

}  // namespace felis::optimize
