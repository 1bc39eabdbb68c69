// checkpoint.bin of both pagmo runners: a magic word, the run signature (a resume must agree with
// it), then the runner's own state (generation, pagmo algorithm and population, ...) through
// Boost.Serialization. Included only by nsga2_runner.cpp and cmaes_runner.cpp (pagmo's headers).
#pragma once

#include <filesystem>
#include <fstream>
#include <pagmo/s11n.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

#include "engine/common/atomic_file.hpp"

namespace felis::optimize::detail {

/// Writes magic, signature and then `write(archive)` atomically to `file`.
template <typename Write>
void save_checkpoint(const std::filesystem::path& file, const std::string& magic,
                     const std::string& signature, const Write& write) {
  std::ostringstream buffer;
  {
    boost::archive::binary_oarchive archive(buffer);
    archive << magic << signature;
    write(archive);
  }
  write_file_atomically(file, buffer.str());
}

/// Reads a checkpoint written by save_checkpoint with the same magic and signature, then calls
/// `read(archive)`. Throws std::invalid_argument for another signature (a resume with other
/// settings) and std::runtime_error for a file that is not such a checkpoint.
template <typename Read>
void load_checkpoint(const std::filesystem::path& file, const std::string& magic,
                     const std::string& signature, const Read& read) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  std::istringstream buffer(content.str());
  std::string stored_magic, stored_signature;
  try {
    boost::archive::binary_iarchive archive(buffer);
    archive >> stored_magic;
    if (stored_magic != magic) {
      throw std::runtime_error("not a checkpoint of this algorithm and felis version (" +
                               stored_magic + ")");
    }
    archive >> stored_signature;
    if (stored_signature != signature) {
      throw std::invalid_argument(
          "cannot resume: " + file.string() +
          " was made with different settings (algorithm, population, seed, operators, parameter "
          "set, objective, scenarios or duration); run without --resume to start again");
    }
    read(archive);
  } catch (const boost::archive::archive_exception& e) {
    throw std::runtime_error("cannot read checkpoint " + file.string() + ": " + e.what());
  }
}

}  // namespace felis::optimize::detail
