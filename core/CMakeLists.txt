configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/coopt/version.h @ONLY)

# coopt::core: plants, problems, transcriptions, the NLP, verification, error estimates and
# sensitivities; no files, no JSON, no printing (coopt::study and coopt::io, in study/ and
# io/ here, build on it). Shared, so that the coopt program and the problem plugins it loads share one copy.
add_library(coopt_core SHARED
  src/augmented_plant.cpp
  src/augmented_problem.cpp
  src/collocated_trajectory.cpp
  src/collocation_options.cpp
  src/constraint_violations.cpp
  src/design_collocation.cpp
  src/design_sensitivity.cpp
  src/design_collocation_scaling.cpp
  src/design_collocation_patterns.cpp
  src/hermite_simpson.cpp
  src/interval_defect.cpp
  src/lobatto_defect.cpp
  src/open_loop_verification.cpp
  src/plugin_loader.cpp
  src/problem_registry.cpp
  src/random_guess.cpp
  src/residual_error.cpp
  src/trajectory.cpp
  src/trajectory_problem.cpp
  src/typical_magnitude.cpp)
add_library(coopt::core ALIAS coopt_core)
set_target_properties(coopt_core PROPERTIES OUTPUT_NAME coopt_core EXPORT_NAME core
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(coopt_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(coopt_core PUBLIC cxx_std_17)
target_link_libraries(coopt_core
  PUBLIC Eigen3::Eigen Ceres::ceres
  PRIVATE Boost::headers ${CMAKE_DL_LIBS} coopt_warnings)

install(TARGETS coopt_core EXPORT cooptTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/coopt ${CMAKE_CURRENT_BINARY_DIR}/include/coopt
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
