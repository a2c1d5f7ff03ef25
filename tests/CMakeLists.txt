# Tests mirror the source tree: tests/engine/<concern>, tests/devices/<backend>, tests/app/<part>.
add_subdirectory(support)
foreach(area engine devices widgets app)
  file(GLOB parts LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/${area}
       ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*)
  foreach(part ${parts})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/${part}/CMakeLists.txt)
      add_subdirectory(${area}/${part})
    endif()
  endforeach()
endforeach()
add_subdirectory(layering)
add_subdirectory(packaging)
