# Everything that touches the world: device interfaces and their backends.

add_library(reachstim_devices_interfaces INTERFACE)
add_library(reachstim::device_interfaces ALIAS reachstim_devices_interfaces)
target_include_directories(reachstim_devices_interfaces INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_devices_interfaces INTERFACE reachstim::common)

foreach(backend serial sim sciencemode sciencemode1 sciencemode2 sciencemode4 exo_board camera tracker gaze link eye_tracker)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${backend}/CMakeLists.txt)
    add_subdirectory(${backend})
  endif()
endforeach()
