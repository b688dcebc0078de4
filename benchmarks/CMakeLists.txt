find_package(benchmark REQUIRED)

add_executable(coopt_benchmarks bat_benchmark.cpp hessian_jet_benchmark.cpp tasks_benchmark.cpp)
target_link_libraries(coopt_benchmarks
  PRIVATE coopt::problems coopt::core benchmark::benchmark_main coopt_warnings)

# Accuracy versus step count (benchmarks/README.md), on coopt::study's mesh ladder.
add_executable(coopt_convergence convergence_benchmark.cpp)
target_link_libraries(coopt_convergence PRIVATE coopt::io coopt::study coopt::problems CLI11::CLI11 coopt_warnings)

# Whole solves, repeated: iterations, medians, our share of the time, growth with K.
add_executable(coopt_solve_benchmark solve_benchmark.cpp)
target_link_libraries(coopt_solve_benchmark PRIVATE coopt::ipopt coopt::problems CLI11::CLI11 coopt_warnings)

# Mesh refinement against uniform meshes: time and nodes to a re-simulation error.
add_executable(coopt_time_to_accuracy time_to_accuracy_benchmark.cpp)
target_link_libraries(coopt_time_to_accuracy PRIVATE coopt::io coopt::study coopt::problems CLI11::CLI11 coopt_warnings)

# The bat's solve split (Ipopt's own time against our evaluations, per call, on 1 and 2
# threads) and its studies' times, cold and warm.
add_executable(coopt_speed speed_benchmark.cpp)
target_link_libraries(coopt_speed PRIVATE coopt::study coopt::problems CLI11::CLI11 coopt_warnings)
