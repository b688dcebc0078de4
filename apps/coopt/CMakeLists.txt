# Figures come from apps/plot/coopt_plot.py, run with Debian's Python (which has
# python3-matplotlib) in preference to whatever python3 is first on PATH.
find_program(COOPT_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(COOPT_PYTHON python3)
if(NOT COOPT_PYTHON)
  set(COOPT_PYTHON /usr/bin/python3)
endif()
# The command line only: argument parsing, printing, exit codes. Solving is coopt::study's,
# files and settings text coopt::io's.
add_executable(coopt main.cpp solve_args.cpp plot_runner.cpp
               multistart_command.cpp multistart_report.cpp study_merge.cpp sweep_command.cpp study_jobs.cpp
               pareto_command.cpp point_files.cpp job_hint.cpp interrupt.cpp
               study_manifest.cpp study_resume.cpp tasks_command.cpp phases_command.cpp task_files.cpp task_front_command.cpp program_notes.cpp)
target_compile_definitions(coopt PRIVATE COOPT_PYTHON="${COOPT_PYTHON}"
                           COOPT_SOURCE_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/apps/plot/coopt_plot.py"
                           COOPT_SOURCE_MULTISTART_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/apps/plot/multistart_plot.py"
                           COOPT_SOURCE_STUDY_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/apps/plot/coopt_study_plot.py")
target_link_libraries(coopt PRIVATE coopt::io coopt::study coopt::problems CLI11::CLI11
                      nlohmann_json::nlohmann_json coopt_warnings)
install(FILES ${PROJECT_SOURCE_DIR}/apps/plot/coopt_plot.py ${PROJECT_SOURCE_DIR}/apps/plot/coopt_phases.py
        ${PROJECT_SOURCE_DIR}/apps/plot/multistart_plot.py
        ${PROJECT_SOURCE_DIR}/apps/plot/coopt_study_plot.py DESTINATION ${CMAKE_INSTALL_DATADIR}/coopt)
# The installed program finds the installed libraries next to it.
set_target_properties(coopt PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS coopt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
