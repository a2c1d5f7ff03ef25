# What `cmake --install` puts on a clinic's machine, and the Debian package CPack makes of it
# (scripts/package.sh). Task definitions, models and translations are built into the executables;
# the task and model files are installed beside them for reference only.
include(GNUInstallDirs)

# Man pages from the programs' own --help texts (cmake/man_page.cmake).
set(man_pages)
foreach(program reachstim reachstim-cli)
  set(page ${CMAKE_BINARY_DIR}/man/${program}.1.gz)
  add_custom_command(
    OUTPUT ${page}
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${program}> -DNAME=${program}
            -DSOURCE=${PROJECT_SOURCE_DIR}/resources/man/${program}.roff -DVERSION=${PROJECT_VERSION}
            -DOUT=${page} -P ${PROJECT_SOURCE_DIR}/cmake/man_page.cmake
    DEPENDS ${program} ${PROJECT_SOURCE_DIR}/resources/man/${program}.roff
            ${PROJECT_SOURCE_DIR}/cmake/man_page.cmake
    COMMENT "Man page of ${program}"
    VERBATIM)
  list(APPEND man_pages ${page})
endforeach()
add_custom_target(man_pages ALL DEPENDS ${man_pages})

install(TARGETS reachstim reachstim-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES resources/desktop/reachstim.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES resources/icons/reachstim.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES resources/udev/99-reachstim-ftdi.rules resources/udev/99-reachstim-kinect.rules
        DESTINATION lib/udev/rules.d)
install(DIRECTORY resources/tasks resources/models resources/camera DESTINATION ${CMAKE_INSTALL_DATADIR}/reachstim)
set(doc_dir ${CMAKE_INSTALL_DATADIR}/doc/reachstim)  # Debian's place: the package's name
install(FILES README.md DESTINATION ${doc_dir})
install(DIRECTORY docs/ DESTINATION ${doc_dir} FILES_MATCHING PATTERN "*.md" PATTERN screenshots EXCLUDE)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME reachstim)
set(CPACK_PACKAGE_VENDOR "ReachStim")
set(CPACK_PACKAGE_CONTACT "ReachStim engineers <engineers@reachstim.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # reachstim_VERSION_amd64.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# Shared-library dependencies come from dpkg-shlibdeps; Qt's plug-ins are loaded at run time, so the
# database drivers (SQLite files, PostgreSQL servers) are named by hand.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt6sql6-sqlite, libqt6sql6-psql")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "NMES arm neuroprosthesis with a lockable passive exoskeleton\n\
 ReachStim moves the arm of a person with high tetraplegia by neuromuscular\n\
 electrical stimulation, after the MUNDUS arm neuroprosthesis (Klauer et al.\n\
 2014): calibration wizard, gaze-driven task control, live plots, trial\n\
 records and PDF reports. It runs on a virtual patient without hardware.")
include(CPack)
