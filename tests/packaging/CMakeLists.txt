# The Debian package (cmake/Packaging.cmake): built by CPack from this build, unpacked with dpkg-deb,
# and its reachstim-cli run on a headless trial.
add_test(NAME tst_package
         COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/package_check
                 -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_package.cmake)
set_tests_properties(tst_package PROPERTIES LABELS integration TIMEOUT 600)
