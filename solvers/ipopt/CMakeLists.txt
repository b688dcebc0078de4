# coopt::ipopt: the solver adapter. Ipopt stays private: no public header of coopt includes it.
add_library(coopt_ipopt SHARED src/ipopt_solver.cpp src/ipopt_options.cpp src/solver_status.cpp src/nlp_adapter.cpp)
add_library(coopt::ipopt ALIAS coopt_ipopt)
set_target_properties(coopt_ipopt PROPERTIES OUTPUT_NAME coopt_ipopt EXPORT_NAME ipopt
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(coopt_ipopt PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(coopt_ipopt PUBLIC cxx_std_17)
target_link_libraries(coopt_ipopt PUBLIC coopt::core PRIVATE PkgConfig::IPOPT coopt_warnings)
install(TARGETS coopt_ipopt EXPORT cooptTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/coopt DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
