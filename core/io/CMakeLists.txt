# coopt::io: results as files (solution.json, trajectory.csv, failed.json, outcome.json,
# the study tables), the settings parser (--set/--config text to typed problem edits and
# back), job lists and the child-process executor of a multi-start.
coopt_add_library(coopt_io io SOURCES
  src/atomic_file.cpp
  src/job_list.cpp
  src/json_file.cpp
  src/multistart_file.cpp
  src/outcome_file.cpp
  src/outcome_reader.cpp
  src/problem_description.cpp
  src/program_request.cpp
  src/program_solution_reader.cpp
  src/settings.cpp
  src/solution_files.cpp
  src/solution_reader.cpp
  src/solve_request.cpp
  src/solve_summary.cpp
  src/task_description.cpp
  src/task_settings.cpp
  src/tasks_file.cpp
  src/start_executors.cpp
  src/study_table.cpp)
target_link_libraries(coopt_io PUBLIC coopt::study PRIVATE nlohmann_json::nlohmann_json)
