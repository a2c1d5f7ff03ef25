# The layering of docs/ARCHITECTURE.md, checked on the sources: which folder may include what, and that
# no namespace is declared in two layers. Run as a test: cmake -DROOT=<source dir> -P check_layering.cmake
cmake_minimum_required(VERSION 3.25)

set(violations "")

# forbid(<folder> <regex of forbidden include targets> [EXCEPT <file regex>])
function(forbid folder pattern)
  cmake_parse_arguments(ARG "" "EXCEPT" "" ${ARGN})
  file(GLOB_RECURSE sources RELATIVE ${ROOT} ${ROOT}/${folder}/*.h ${ROOT}/${folder}/*.cpp)
  foreach(source ${sources})
    if(ARG_EXCEPT AND source MATCHES "${ARG_EXCEPT}")
      continue()
    endif()
    file(STRINGS ${ROOT}/${source} includes REGEX "^#include [<\"](${pattern})")
    foreach(line ${includes})
      list(APPEND violations "${source}: ${line}")
    endforeach()
  endforeach()
  set(violations "${violations}" PARENT_SCOPE)
endfunction()

# engine decides: no Qt, no devices, no application.
forbid(engine "Q|app/|devices/|widgets/")
# devices touch the world: never the application or the widgets.
forbid(devices "app/|widgets/")
# widgets show models and emit intents.
forbid(widgets "app/|devices/sim/")
# The bedside layer's tick side: Qt-free, and no backend but through devices/interfaces.
forbid(app/bedside "Q|devices/sim/|app/gui/|app/cli/|app/backends/|app/storage/|app/reports/|widgets/"
       EXCEPT "^app/bedside/files/")
forbid(app/bedside/files "devices/sim/|app/gui/|app/cli/|app/backends/|widgets/")
# The GUI shows and commands: no simulator, no CLI; only main.cpp (the composition root) names the factory.
forbid(app/gui "devices/sim/|app/cli/|tools/|tests/")
forbid(app/gui "app/backends/" EXCEPT "^app/gui/main\\.cpp$")
# Front ends sit beside each other.
forbid(app/cli "app/gui/|widgets/|tools/|tests/")
# The translations serve both front ends: Qt Core only, nothing of the application.
forbid(app/i18n "app/(bedside|backends|cli|gui|reports|settings|storage|task_files)/|widgets/|devices/|QtGui|QtWidgets")
# The emulator puts the virtual patient behind the devices' own protocols: devices only, no Qt.
forbid(app/emulator "Q|app/(bedside|backends|cli|gui|i18n|reports|settings|storage|task_files)/|widgets/")
# Storage stores (Qt Sql), reports report.
forbid(app/storage "app/reports/|app/gui/|app/cli/|app/bedside/|QtGui|QPdfWriter|QPainter")
forbid(app/reports "app/gui/|app/cli/")

# One namespace, one layer: reachstim::<name> is declared under one of engine, devices, widgets, app.
file(GLOB_RECURSE all RELATIVE ${ROOT} ${ROOT}/engine/*.h ${ROOT}/engine/*.cpp ${ROOT}/devices/*.h
     ${ROOT}/devices/*.cpp ${ROOT}/widgets/*.h ${ROOT}/widgets/*.cpp ${ROOT}/app/*.h ${ROOT}/app/*.cpp)
foreach(source ${all})
  string(REGEX MATCH "^[a-z]+" layer ${source})
  file(STRINGS ${ROOT}/${source} declarations REGEX "^namespace reachstim::[a-z_]+ \\{")
  foreach(line ${declarations})
    string(REGEX REPLACE "^namespace reachstim::([a-z_]+).*" "\\1" ns "${line}")
    if(DEFINED layer_of_${ns} AND NOT layer_of_${ns} STREQUAL layer)
      list(APPEND violations "${source}: namespace reachstim::${ns} is also declared in ${layer_of_${ns}}/")
    endif()
    set(layer_of_${ns} ${layer})
  endforeach()
endforeach()

if(violations)
  list(JOIN violations "\n  " text)
  message(FATAL_ERROR "layering violations:\n  ${text}")
endif()
message(STATUS "layering holds")
