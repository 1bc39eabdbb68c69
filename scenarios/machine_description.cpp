#include "scenarios/machine_description.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <thread>

namespace felis::scenarios {
namespace {

// The value of the first "<key>\t: value" line of a /proc file, or "".
std::string proc_value(const char* file, const std::string& key) {
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key, 0) != 0) continue;
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string value = line.substr(colon + 1);
    const std::size_t first = value.find_first_not_of(" \t");
    return first == std::string::npos ? "" : value.substr(first);
  }
  return "";
}

}  // namespace

std::string machine_description() {
  std::string text = proc_value("/proc/cpuinfo", "model name");
  if (text.empty()) text = "unknown CPU";
  text += ", " + std::to_string(std::thread::hardware_concurrency()) + " hardware threads";
  const std::string memory = proc_value("/proc/meminfo", "MemTotal");  // "24576000 kB"
  if (!memory.empty()) {
    char gib[32];
    std::snprintf(gib, sizeof gib, "%.0f", std::stod(memory) / (1024.0 * 1024.0));
    text += ", " + std::string(gib) + " GiB";
  }
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) == 0) text += ", host " + std::string(host);
  return text;
}

}  // namespace felis::scenarios
