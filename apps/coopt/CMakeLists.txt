# The solve pipeline (transcribe, solve, verify, record) is a library so tests drive it too.
add_library(coopt_runner solve_args.cpp solve_pipeline.cpp solve_summary.cpp problem_description.cpp problem_settings.cpp
            outcome_file.cpp run_outcome.cpp optimum_clusters.cpp job_list.cpp multistart.cpp
            study_point.cpp continuation.cpp sweep_plan.cpp pareto_measure.cpp pareto_front.cpp study_table.cpp)
add_library(coopt::runner ALIAS coopt_runner)
target_include_directories(coopt_runner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(coopt_runner PUBLIC coopt::core coopt::ipopt CLI11::CLI11 PRIVATE nlohmann_json::nlohmann_json coopt_warnings)

# Figures come from apps/plot/coopt_plot.py, run with Debian's Python (which has
# python3-matplotlib) in preference to whatever python3 is first on PATH.
find_program(COOPT_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(COOPT_PYTHON python3)
if(NOT COOPT_PYTHON)
  set(COOPT_PYTHON /usr/bin/python3)
endif()
add_executable(coopt main.cpp plot_runner.cpp multistart_command.cpp multistart_report.cpp study_merge.cpp
               sweep_command.cpp study_jobs.cpp pareto_command.cpp)
target_compile_definitions(coopt PRIVATE COOPT_PYTHON="${COOPT_PYTHON}"
                           COOPT_SOURCE_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/apps/plot/coopt_plot.py"
                           COOPT_SOURCE_MULTISTART_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/apps/plot/multistart_plot.py"
                           COOPT_SOURCE_STUDY_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/apps/plot/coopt_study_plot.py")
target_link_libraries(coopt PRIVATE coopt::runner coopt::problems CLI11::CLI11 nlohmann_json::nlohmann_json coopt_warnings)
install(FILES ${PROJECT_SOURCE_DIR}/apps/plot/coopt_plot.py ${PROJECT_SOURCE_DIR}/apps/plot/multistart_plot.py
        ${PROJECT_SOURCE_DIR}/apps/plot/coopt_study_plot.py DESTINATION ${CMAKE_INSTALL_DATADIR}/coopt)
# The installed program finds the installed libcoopt_core next to it.
set_target_properties(coopt PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS coopt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
