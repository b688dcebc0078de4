# coopt_add_library(<target> <export name> SOURCES ...): one of coopt's installed libraries.
# Shared, so that the coopt program and the plugins it loads share one copy of each; its
# public headers are ./include (installed as they are), its alias coopt::<export name>, and
# it joins the exported package (find_package(coopt)).
function(coopt_add_library target export_name)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  add_library(${target} SHARED ${ARG_SOURCES})
  add_library(coopt::${export_name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES OUTPUT_NAME ${target} EXPORT_NAME ${export_name}
                        VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_link_libraries(${target} PRIVATE coopt_warnings)
  install(TARGETS ${target} EXPORT cooptTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/coopt DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
