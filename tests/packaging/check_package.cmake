# Builds the .deb from the build tree, checks its contents and dependencies, unpacks it and runs the
# unpacked reachstim-cli on a headless drinking trial. Script mode: -DBUILD= -DWORK= -DVERSION=.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
run(cpack -G DEB --config ${BUILD}/CPackConfig.cmake -B ${WORK})
set(deb ${WORK}/reachstim_${VERSION}_amd64.deb)
if(NOT EXISTS ${deb})
  file(GLOB made ${WORK}/*.deb)
  message(FATAL_ERROR "expected ${deb}, CPack made: ${made}")
endif()

run(dpkg-deb --field ${deb} Package Version Architecture Depends)
set(fields "${output}")
foreach(expected "Package: reachstim" "Version: ${VERSION}" "Architecture: amd64" "libqt6widgets6"
                 "libqt6serialport6" "libqt6sql6-sqlite" "libqt6sql6-psql" "libqcustomplot" "libmujoco")
  string(FIND "${fields}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the package's control fields lack '${expected}':\n${fields}")
  endif()
endforeach()

run(dpkg-deb --contents ${deb})
set(contents "${output}")
foreach(path ./usr/bin/reachstim ./usr/bin/reachstim-cli ./usr/share/applications/reachstim.desktop
             ./usr/share/icons/hicolor/scalable/apps/reachstim.svg ./usr/share/man/man1/reachstim.1.gz
             ./usr/share/man/man1/reachstim-cli.1.gz ./usr/share/reachstim/tasks/drinking.json
             ./usr/share/reachstim/models/exo_arm.xml ./usr/lib/udev/rules.d/99-reachstim-ftdi.rules
             ./usr/lib/udev/rules.d/99-reachstim-kinect.rules
             ./usr/share/doc/reachstim/README.md)
  string(FIND "${contents}" " ${path}\n" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the package lacks ${path}:\n${contents}")
  endif()
endforeach()

# The man page of reachstim-cli documents every command the program lists.
run(dpkg-deb -x ${deb} ${WORK}/root)
set(cli ${WORK}/root/usr/bin/reachstim-cli)
run(${cli} help)
string(REGEX MATCHALL "\n  [a-z]+ " commands "${output}")
run(gzip -dc ${WORK}/root/usr/share/man/man1/reachstim-cli.1.gz)
set(man "${output}")
foreach(command ${commands})
  string(STRIP "${command}" command)
  if(NOT command STREQUAL "help")
    string(FIND "${man}" ".SS ${command}\n" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "the man page of reachstim-cli has no section for '${command}'")
    endif()
  endif()
endforeach()

# The unpacked program runs on its own: a headless drinking trial writes its report.
run(${cli} trial --subject S1 --task drinking --out ${WORK}/trial)
foreach(file summary.json movements.csv timeseries.csv events.csv calibration.json)
  if(NOT EXISTS ${WORK}/trial/${file})
    message(FATAL_ERROR "the unpacked reachstim-cli wrote no ${file}")
  endif()
endforeach()
file(READ ${WORK}/trial/summary.json summary)
string(JSON outcome ERROR_VARIABLE no_outcome GET "${summary}" outcomes 0)
if(no_outcome OR NOT outcome STREQUAL "completed")
  message(FATAL_ERROR "the unpacked trial did not complete (${outcome}${no_outcome}):\n${summary}")
endif()
message(STATUS "package ${deb}: contents, dependencies, man page and a headless trial checked")
