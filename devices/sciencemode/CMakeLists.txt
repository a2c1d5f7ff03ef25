# What the framed ScienceMode protocols (2 and 3/4) share: the byte stuffing. Plain C++, no Qt.
add_library(reachstim_sciencemode_framing STATIC byte_stuffing.cpp)
add_library(reachstim::sciencemode_framing ALIAS reachstim_sciencemode_framing)
target_include_directories(reachstim_sciencemode_framing PUBLIC ${PROJECT_SOURCE_DIR})
set_target_properties(reachstim_sciencemode_framing PROPERTIES AUTOMOC OFF)
