# coopt::study: solve(problem, options) -> report, typed problem edits, continuation,
# sweeps, Pareto fronts, multi-start and its in-process executor, clustering, the mesh
# ladder. Takes typed values only: no command-line text, no files, nothing printed.
coopt_add_library(coopt_study study SOURCES
  src/constraint_junctions.cpp
  src/continuation.cpp
  src/input_switches.cpp
  src/mesh_ladder.cpp
  src/mesh_refinement.cpp
  src/multipliers.cpp
  src/multistart.cpp
  src/optimum_clusters.cpp
  src/pareto.cpp
  src/pareto_front.cpp
  src/pareto_measure.cpp
  src/phase_chain.cpp
  src/point_report.cpp
  src/price_of_sharing.cpp
  src/problem_edit.cpp
  src/program_report.cpp
  src/solve.cpp
  src/solve_report.cpp
  src/study_point.cpp
  src/sweep.cpp
  src/sweep_plan.cpp
  src/task_front.cpp)
target_link_libraries(coopt_study PUBLIC coopt::core coopt::ipopt)
