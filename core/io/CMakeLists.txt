# coopt::io: results as files (solution.json, trajectory.csv, failed.json, outcome.json,
# the study tables), the settings parser (--set/--config text to typed problem edits and
# back), job lists and the child-process executor of a multi-start.
add_library(coopt_io SHARED
  src/atomic_file.cpp
  src/job_list.cpp
  src/multistart_file.cpp
  src/outcome_file.cpp
  src/outcome_reader.cpp
  src/settings.cpp
  src/solution_files.cpp
  src/solution_reader.cpp
  src/start_executors.cpp
  src/study_table.cpp)
add_library(coopt::io ALIAS coopt_io)
set_target_properties(coopt_io PROPERTIES OUTPUT_NAME coopt_io EXPORT_NAME io
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(coopt_io PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(coopt_io PUBLIC coopt::study PRIVATE nlohmann_json::nlohmann_json coopt_warnings)
install(TARGETS coopt_io EXPORT cooptTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/coopt DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
