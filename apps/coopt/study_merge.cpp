#include "study_merge.h"

#include <algorithm>
#include <iostream>
#include <stdexcept>

#include "multistart_report.h"
#include "study_jobs.h"

namespace coopt {

using io::RunOutcome;

const std::map<std::string, StudyReport>& knownStudies() {
  static const std::map<std::string, StudyReport> studies = {
      {"multistart", [](const std::vector<RunOutcome>& jobs, int missing, const std::string& out, std::ostream& table) {
         return reportMultistart(jobs, missing, out, table);
       }},
      {"sweep", reportSweep},
      {"pareto", reportPareto}};
  return studies;
}

int mergeStudies(const std::vector<std::string>& directories, const std::string& out, std::ostream& table) {
  std::map<std::string, std::vector<RunOutcome>> by_study;
  int missing = 0;
  try {
    const std::vector<RunOutcome> outcomes = io::collectOutcomes(directories, missing);
    for (const RunOutcome& o : outcomes)
      if (o.run.problem.name != outcomes.front().run.problem.name)
        throw std::invalid_argument("mixed problems: " + outcomes.front().dir + " solved '" +
                                    outcomes.front().run.problem.name + "', " + o.dir + " solved '" + o.run.problem.name +
                                    "'");
    for (const RunOutcome& o : outcomes) {
      const auto study = o.labels.find("study");
      if (study == o.labels.end())
        throw std::invalid_argument(o.dir + "/outcome.json has no labels.study (the jobs of a study carry --label study=NAME)");
      if (!knownStudies().count(study->second)) {
        std::string known;
        for (const auto& [name, report] : knownStudies()) known += (known.empty() ? "" : ", ") + name;
        throw std::invalid_argument("unknown study '" + study->second + "' in " + o.dir + "/outcome.json (coopt merge knows: " +
                                    known + ")");
      }
      by_study[study->second].push_back(o);
    }
  } catch (const std::invalid_argument& e) {
    std::cerr << "coopt: " << e.what() << "\n";
    return 2;
  }
  int status = 0;
  for (const auto& [name, jobs] : by_study) status = std::max(status, knownStudies().at(name)(jobs, missing, out, table));
  return status;
}

}  // namespace coopt
