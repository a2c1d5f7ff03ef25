# The eye tracker: Pupil Core over its network API (docs/REALTIME_GAZE_TRACKING.md 2.3). ZeroMQ through
# cppzmq (header-only, over libzmq from pkg-config) and msgpack-cxx (header-only); both Debian packages
# are in scripts/install-deps.sh. Qt-free.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZMQ REQUIRED IMPORTED_TARGET GLOBAL libzmq)
find_package(msgpackc-cxx CONFIG REQUIRED NAMES msgpack-cxx msgpack)  # Debian: cmake/msgpackc-cxx/msgpack-config.cmake
set_target_properties(msgpackc-cxx PROPERTIES IMPORTED_GLOBAL TRUE)  # the tests' fake Pupil encodes too
find_package(Threads REQUIRED)

add_library(reachstim_pupil_codec STATIC pupil_surface.cpp)
add_library(reachstim::pupil_codec ALIAS reachstim_pupil_codec)
target_include_directories(reachstim_pupil_codec PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_pupil_codec PUBLIC reachstim::device_interfaces PRIVATE msgpackc-cxx)
set_target_properties(reachstim_pupil_codec PROPERTIES AUTOMOC OFF)

add_library(reachstim_pupil STATIC pupil_client.cpp)
add_library(reachstim::pupil ALIAS reachstim_pupil)
target_link_libraries(reachstim_pupil PUBLIC reachstim::pupil_codec reachstim::runtime PkgConfig::ZMQ Threads::Threads)
set_target_properties(reachstim_pupil PROPERTIES AUTOMOC OFF)
