# The colour-marker camera (docs/CAMERA_TRACKER.md). The tracking itself (segmentation, deprojection) is
# plain C++ over OpenCV's core and imgproc; the sources add the files (Qt Core's JSON, imgcodecs) and the
# Kinect (libfreenect). Never OpenCV's highgui: it links Qt 5 (docs/REALTIME_GAZE_TRACKING.md 3.2).
add_library(reachstim_marker_tracking STATIC marker_tracking.cpp)
add_library(reachstim::marker_tracking ALIAS reachstim_marker_tracking)
target_include_directories(reachstim_marker_tracking PUBLIC ${PROJECT_SOURCE_DIR} ${OpenCV_INCLUDE_DIRS})
target_link_libraries(reachstim_marker_tracking PUBLIC Eigen3::Eigen opencv_core opencv_imgproc)

add_library(reachstim_camera STATIC camera_files.cpp replay_folder.cpp replay_source.cpp
                                     replay_tracking.cpp camera_tracker.cpp)
add_library(reachstim::camera ALIAS reachstim_camera)
target_link_libraries(reachstim_camera PUBLIC reachstim::marker_tracking reachstim::device_interfaces
                      opencv_imgcodecs Qt6::Core Threads::Threads)
set_target_properties(reachstim_camera PROPERTIES AUTOMOC OFF)

# libfreenect is optional: without it the kinect1 spec says the build lacks it.
find_package(Threads REQUIRED)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(FREENECT QUIET IMPORTED_TARGET libfreenect)
endif()
if(FREENECT_FOUND)
  message(STATUS "libfreenect ${FREENECT_VERSION}: the kinect1 camera is built")
  target_sources(reachstim_camera PRIVATE kinect1_source.cpp)
  target_link_libraries(reachstim_camera PRIVATE PkgConfig::FREENECT)
else()
  message(STATUS "libfreenect not found: the kinect1 camera is left out")
  target_sources(reachstim_camera PRIVATE kinect1_unavailable.cpp)
endif()
