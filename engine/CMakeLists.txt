# The engine: everything that decides. Plain C++20 + Eigen, no Qt, no I/O.
#
# Each concern (kinematics, identification, control, ...) is its own small library created with
# reachstim_engine_library(); reachstim::engine bundles all of them for the executables. Engine
# targets never see Qt's include directories, so a Qt include in engine/ fails to compile, and the
# check at the end of this file fails the configure step if any engine target links Qt.

set_property(GLOBAL PROPERTY REACHSTIM_ENGINE_TARGETS "")

# reachstim_engine_library(<concern> SOURCES ... [DEPENDS reachstim::other ...])
function(reachstim_engine_library concern)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  set(target reachstim_engine_${concern})
  add_library(${target} STATIC ${ARG_SOURCES})
  add_library(reachstim::${concern} ALIAS ${target})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PUBLIC Eigen3::Eigen reachstim_engine_common ${ARG_DEPENDS})
  # No Qt here, so nothing for moc to do: skipping AUTOMOC saves an empty translation unit per library.
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON AUTOMOC OFF)
  set_property(GLOBAL APPEND PROPERTY REACHSTIM_ENGINE_TARGETS ${target})
endfunction()

# Header-only shared vocabulary (joint and muscle names, Result<T>).
add_library(reachstim_engine_common INTERFACE)
add_library(reachstim::common ALIAS reachstim_engine_common)
target_include_directories(reachstim_engine_common INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_engine_common INTERFACE Eigen3::Eigen)

# Concerns are added in dependency order; a folder joins the build once it has a CMakeLists.txt.
foreach(concern kinematics stimulation identification control safety runtime motion tasks setup trials gaze)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${concern}/CMakeLists.txt)
    add_subdirectory(${concern})
  endif()
endforeach()

get_property(engine_targets GLOBAL PROPERTY REACHSTIM_ENGINE_TARGETS)
add_library(reachstim_engine INTERFACE)
add_library(reachstim::engine ALIAS reachstim_engine)
target_link_libraries(reachstim_engine INTERFACE reachstim_engine_common ${engine_targets})

foreach(target ${engine_targets})
  get_target_property(libs ${target} LINK_LIBRARIES)
  foreach(lib ${libs})
    if(lib MATCHES "Qt")
      message(FATAL_ERROR "engine target ${target} links ${lib}: the engine must stay Qt-free")
    endif()
  endforeach()
endforeach()
