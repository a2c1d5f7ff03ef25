# The MUNDUS module link (docs/MODULE_LINK.md): the UDP/XML datagram codec (Qt Core: HMAC-SHA256 and XML)
# and the listener thread that feeds a running trial. Both front ends link it.
add_library(reachstim_link_codec STATIC link_datagram.cpp link_spec.cpp)
target_include_directories(reachstim_link_codec PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_link_codec PUBLIC reachstim::common Qt6::Core)

add_library(reachstim_link STATIC link_listener.cpp)
target_link_libraries(reachstim_link PUBLIC reachstim_link_codec reachstim_bedside)
