# coopt::ipopt: the solver adapter. Ipopt stays private: no public header of coopt includes it.
coopt_add_library(coopt_ipopt ipopt SOURCES src/ipopt_solver.cpp src/ipopt_options.cpp src/solver_status.cpp
                  src/nlp_adapter.cpp)
target_include_directories(coopt_ipopt PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(coopt_ipopt PUBLIC coopt::core PRIVATE PkgConfig::IPOPT)
