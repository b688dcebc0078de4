#include "coopt/io/atomic_file.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <unistd.h>

namespace coopt::io {
namespace {

namespace fs = std::filesystem;

// Beside the target, hidden, and unique to this process: two processes writing into one
// folder never share a temporary file.
fs::path temporaryFor(const fs::path& path) {
  return path.parent_path() / ("." + path.filename().string() + ".tmp" + std::to_string(::getpid()));
}

void renameOver(const fs::path& tmp, const fs::path& path) {
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw std::runtime_error("cannot replace " + path.string() + ": " + ec.message());
  }
}

}  // namespace

void makeOutputDirectory(const std::string& directory) {
  std::error_code ec;
  fs::create_directories(directory, ec);
  if (ec || !fs::is_directory(directory))
    throw std::runtime_error("cannot create output directory " + directory + (ec ? ": " + ec.message() : ""));
}

void writeFileAtomically(const std::string& path_text, const std::string& text) {
  const fs::path path(path_text);
  if (path.has_parent_path()) makeOutputDirectory(path.parent_path().string());
  const fs::path tmp = temporaryFor(path);
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f << text;
    f.flush();
    if (!f) {
      std::error_code ignored;
      fs::remove(tmp, ignored);
      throw std::runtime_error("cannot write " + tmp.string());
    }
  }
  renameOver(tmp, path);
}

void copyFileAtomically(const std::string& from, const std::string& to) {
  const fs::path tmp = temporaryFor(to);
  std::error_code ec;
  fs::copy_file(from, tmp, fs::copy_options::overwrite_existing, ec);
  if (ec) throw std::runtime_error("cannot copy " + from + " to " + to + ": " + ec.message());
  renameOver(tmp, to);
}

}  // namespace coopt::io
