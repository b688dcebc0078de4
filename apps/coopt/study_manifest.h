// study_manifest.h: DIR/study.json, what study a folder holds, so that `--resume DIR`
// continues only the same study: the command (multistart, sweep, pareto) and every argument
// that decides its points' results (not --jobs or --out, which do not). A study writes it
// before its first point; a resume compares it with its own and refuses another study.
#pragma once

#include <string>
#include <vector>

namespace coopt {

struct StudyManifest {
  std::string command;                 ///< "multistart", "sweep" or "pareto"
  std::vector<std::string> arguments;  ///< as on a command line, paths absolute
};

/// Writes DIR/study.json atomically; throws std::runtime_error naming the path.
void writeStudyManifest(const std::string& directory, const StudyManifest& manifest);

/// Throws std::invalid_argument if DIR/study.json is missing or unreadable ("nothing to
/// resume"), or holds another study (naming the first argument that differs).
void checkStudyManifest(const std::string& directory, const StudyManifest& manifest);

}  // namespace coopt
