configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/coopt/version.h @ONLY)

# coopt::core: plants, problems, transcriptions, the NLP, verification, error estimates and
# sensitivities; no files, no JSON, no printing (coopt::study and coopt::io, in study/ and
# io/ here, build on it).
coopt_add_library(coopt_core core SOURCES
  src/augmented_plant.cpp
  src/augmented_problem.cpp
  src/bound_check.cpp
  src/co_design_problem.cpp
  src/collocated_trajectory.cpp
  src/collocation_options.cpp
  src/constraint_violations.cpp
  src/derivative_check.cpp
  src/design_collocation.cpp
  src/design_collocation_terms.cpp
  src/design_sensitivity.cpp
  src/generic_stand_ins.cpp
  src/hermite_simpson.cpp
  src/hessian_jet_kernels_narrow.cpp
  src/hessian_jet_kernels_wide.cpp
  src/integral_state_plant.cpp
  src/interval_defect.cpp
  src/lobatto_defect.cpp
  src/multiplier_places.cpp
  src/open_loop_verification.cpp
  src/phase_collocation.cpp
  src/phase_collocation_patterns.cpp
  src/phase_collocation_places.cpp
  src/phase_collocation_scaling.cpp
  src/phase_collocation_terms.cpp
  src/plugin_loader.cpp
  src/problem_registry.cpp
  src/problem_terms.cpp
  src/random_guess.cpp
  src/residual_error.cpp
  src/term_rows.cpp
  src/trajectory.cpp
  src/trajectory_problem.cpp
  src/typical_magnitude.cpp
  src/worker_pool.cpp)
# version.h is generated into the build tree, and installed beside the headers.
target_include_directories(coopt_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>)
target_link_libraries(coopt_core
  PUBLIC Eigen3::Eigen Ceres::ceres
  PRIVATE Boost::headers Threads::Threads ${CMAKE_DL_LIBS})

install(DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/include/coopt DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
