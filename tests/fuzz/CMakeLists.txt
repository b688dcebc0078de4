# libFuzzer targets (clang only): configure a separate build with
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCOOPT_BUILD_FUZZERS=ON \
#     -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined"
# and run e.g. build-fuzz/tests/fuzz/fuzz_settings -max_total_time=60 tests/fuzz/corpus/settings
# (bash .ci/fuzz does this; README "Sanitizers and fuzzing").
foreach(target fuzz_settings fuzz_solution_reader)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE coopt::io coopt::problems)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
