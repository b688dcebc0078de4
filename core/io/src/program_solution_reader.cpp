#include "coopt/io/program_solution_reader.h"

#include <stdexcept>

#include "coopt/io/solution_reader.h"
#include "json_file.h"

namespace coopt::io {
namespace {

using nlohmann::json;
using detail::refuse;
const auto& member = detail::field;

// The sections of the file's solve of `problem`: its phases, or its combination's tasks.
const json& sectionsOf(const json& doc, const CoDesignProblem& problem, const std::string& source) {
  const json& name = member(doc, "problem", source);
  if (!name.is_string() || name.get<std::string>() != problem.name)
    refuse(source, "is not a solution of '" + problem.name + "'");
  const std::string kind = problem.phased() ? "phases" : "tasks";
  const json& given = member(doc, "kind", source);
  if (!given.is_string() || given.get<std::string>() != kind)
    refuse(source, "is a solution of " + (given.is_string() ? given.get<std::string>() : std::string("?")) + ", not of " +
                       kind);
  if (problem.phased()) return member(doc, "phases", source);
  const json& combination = member(member(doc, "combinations", source), toString(problem.combination).c_str(), source);
  return member(combination, "tasks", source);
}

}  // namespace

study::ProgramStart readProgramSolution(const std::string& path, const CoDesignProblem& problem) {
  return parseProgramSolution(detail::fileText(path), path, problem);
}

study::ProgramStart parseProgramSolution(const std::string& text, const std::string& source,
                                         const CoDesignProblem& problem) {
  const json doc = detail::parsedJson(text, source);
  const json& sections = sectionsOf(doc, problem, source);
  if (!sections.is_array() || sections.size() != problem.tasks.size())
    refuse(source, "needs a section for each of the " + std::to_string(problem.tasks.size()) + " tasks");
  study::ProgramStart start;
  for (size_t k = 0; k < problem.tasks.size(); ++k) {
    const Task& task = problem.tasks[k];
    const json& name = member(sections[k], "name", source);
    if (!name.is_string() || name.get<std::string>() != task.name)
      refuse(source, "section " + std::to_string(k) + " is not task '" + task.name + "'");
    start.tasks.push_back(parseSolution(sections[k].dump(), source + ", task '" + task.name + "'", task.problem));
  }
  if (!problem.phased()) return start;
  const json& links = member(doc, "links", source);
  if (!links.is_array() || links.size() != problem.links.size())
    refuse(source, "needs an entry for each of the " + std::to_string(problem.links.size()) + " links");
  for (size_t l = 0; l < problem.links.size(); ++l) {
    const json& link = links[l];
    if (!link.is_object() || !link.contains("multipliers")) return {start.z, start.multipliers, start.tasks, {}};
    const json& values = link.at("multipliers");
    Eigen::VectorXd m(values.is_array() ? static_cast<Eigen::Index>(values.size()) : 0);
    for (Eigen::Index r = 0; r < m.size(); ++r) {
      if (!values[r].is_number()) refuse(source, "link '" + problem.links[l].name + "': a multiplier is not a number");
      m(r) = values[r].get<double>();
    }
    start.link_multipliers.push_back(m);
  }
  return start;
}

}  // namespace coopt::io
