# The virtual patient: exoskeleton + arm (MuJoCo), NMES muscles, brakes, encoders and hand tracker.
# No Qt, so the headless tools and benchmarks stay light.

# The MJCF is compiled into the library (loaded through MuJoCo's VFS), so nothing needs a path at
# run time; editing the XML re-runs the configure step.
set(exo_arm_xml ${PROJECT_SOURCE_DIR}/resources/models/exo_arm.xml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${exo_arm_xml})
file(READ ${exo_arm_xml} EXO_ARM_XML)
configure_file(exo_arm_mjcf.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/exo_arm_mjcf.cpp @ONLY)

add_library(reachstim_sim STATIC
  arm_dynamics.cpp
  arm_inertia.cpp
  brake.cpp
  encoder_model.cpp
  hand_kinematics.cpp
  muscle_channel.cpp
  session_variation.cpp
  subject.cpp
  table_objects.cpp
  therapist_guide.cpp
  tracker_model.cpp
  virtual_patient.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/exo_arm_mjcf.cpp
)
add_library(reachstim::sim ALIAS reachstim_sim)
target_include_directories(reachstim_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_sim PUBLIC reachstim::device_interfaces reachstim::common Eigen3::Eigen
                      PRIVATE mujoco::mujoco)
set_target_properties(reachstim_sim PROPERTIES POSITION_INDEPENDENT_CODE ON AUTOMOC OFF)  # no Qt
