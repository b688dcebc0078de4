# coopt::study: solve(problem, options) -> report, typed problem edits, continuation,
# sweeps, Pareto fronts, multi-start and its in-process executor, clustering, the mesh
# ladder. Takes typed values only: no command-line text, no files, nothing printed.
add_library(coopt_study SHARED
  src/continuation.cpp
  src/mesh_ladder.cpp
  src/multistart.cpp
  src/optimum_clusters.cpp
  src/pareto_front.cpp
  src/pareto_measure.cpp
  src/problem_edit.cpp
  src/solve.cpp
  src/solve_report.cpp
  src/study_point.cpp
  src/sweep_plan.cpp)
add_library(coopt::study ALIAS coopt_study)
set_target_properties(coopt_study PROPERTIES OUTPUT_NAME coopt_study EXPORT_NAME study
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(coopt_study PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(coopt_study PUBLIC coopt::core coopt::ipopt PRIVATE coopt_warnings)
install(TARGETS coopt_study EXPORT cooptTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/coopt DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
