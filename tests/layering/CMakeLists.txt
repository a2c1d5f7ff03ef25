# The layering rules of docs/ARCHITECTURE.md, checked on the source tree (no build needed).
add_test(NAME tst_layering COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P
                                   ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
set_tests_properties(tst_layering PROPERTIES LABELS unit)
