#include "study_manifest.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "coopt/io/atomic_file.h"

namespace coopt {
namespace {

std::string path(const std::string& directory) { return directory + "/study.json"; }

std::string joined(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& w : words) text += (text.empty() ? "" : " ") + w;
  return text;
}

}  // namespace

void writeStudyManifest(const std::string& directory, const StudyManifest& m) {
  const nlohmann::ordered_json j = {{"command", m.command}, {"arguments", m.arguments}};
  io::writeFileAtomically(path(directory), j.dump(2) + "\n");
}

void checkStudyManifest(const std::string& directory, const StudyManifest& m) {
  const std::string file = path(directory);
  std::ifstream in(file);
  if (!in) throw std::invalid_argument("--resume " + directory + ": no " + file + ", so no study to resume there");
  StudyManifest saved;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    saved.command = j.at("command").get<std::string>();
    saved.arguments = j.at("arguments").get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument("--resume " + directory + ": " + file + " is not a study record: " + e.what());
  }
  if (saved.command != m.command)
    throw std::invalid_argument("--resume " + directory + ": it holds a " + saved.command + ", not a " + m.command);
  if (saved.arguments == m.arguments) return;
  size_t i = 0;
  while (i < saved.arguments.size() && i < m.arguments.size() && saved.arguments[i] == m.arguments[i]) ++i;
  const auto at = [&](const std::vector<std::string>& a) { return i < a.size() ? "'" + a[i] + "'" : std::string("nothing"); };
  throw std::invalid_argument("--resume " + directory + ": another study is there (its arguments " +
                              joined(saved.arguments) + " differ from these at " + at(saved.arguments) + " against " +
                              at(m.arguments) + "); run it with the same arguments, or into another --out");
}

}  // namespace coopt
