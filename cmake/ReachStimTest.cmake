# The one way tests are registered. Every Qt Test executable goes through this function so that each
# gets a label, a timeout, the offscreen platform and its own temporary folder.
#
#   reachstim_add_test(NAME tst_forward_kinematics
#                      SOURCES tst_forward_kinematics.cpp
#                      LIBRARIES reachstim::kinematics
#                      LABELS unit            # unit | gui | sim | slow
#                      [TIMEOUT 120])
function(reachstim_add_test)
  cmake_parse_arguments(ARG "" "NAME;TIMEOUT" "SOURCES;LIBRARIES;LABELS" ${ARGN})
  if(NOT ARG_NAME OR NOT ARG_SOURCES)
    message(FATAL_ERROR "reachstim_add_test needs NAME and SOURCES")
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  set_target_properties(${ARG_NAME} PROPERTIES AUTOMOC ON)
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBRARIES} Qt6::Test)
  target_include_directories(${ARG_NAME} PRIVATE ${PROJECT_SOURCE_DIR})  # tests/support/ helpers
  target_compile_definitions(${ARG_NAME} PRIVATE
    REACHSTIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    REACHSTIM_BINARY_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  set(tmp ${CMAKE_BINARY_DIR}/test-tmp/${ARG_NAME})
  file(MAKE_DIRECTORY ${tmp})
  add_test(NAME ${ARG_NAME} COMMAND ${ARG_NAME})
  set_tests_properties(${ARG_NAME} PROPERTIES
    LABELS "${ARG_LABELS}"
    TIMEOUT ${ARG_TIMEOUT}
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QT_LOGGING_RULES=*.debug=false;TMPDIR=${tmp}")
endfunction()
