// coopt/io/atomic_file.h: every result file is written to a temporary file beside it and
// renamed over the old one, so an interrupted or failed run never leaves a half-written or
// mixed result, and a reader never sees one.
#pragma once

#include <string>

namespace coopt::io {

/// Writes `text` to `path` through a temporary file and a rename, creating the parent
/// folder if needed. Throws std::runtime_error naming the path that failed.
void writeFileAtomically(const std::string& path, const std::string& text);

/// Copies `from` over `to` the same way.
void copyFileAtomically(const std::string& from, const std::string& to);

/// Creates the folder (and its parents); throws std::runtime_error "cannot create output
/// directory DIR: why".
void makeOutputDirectory(const std::string& directory);

}  // namespace coopt::io
