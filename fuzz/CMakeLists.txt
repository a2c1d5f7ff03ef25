# Fuzz targets for every parser of outside input (docs/SAFETY.md "Fuzzing"). Each target is one file
# defining LLVMFuzzerTestOneInput, built two ways from the same source:
#   -DREACHSTIM_FUZZ=ON (clang, scripts/fuzz.sh): bin/fuzz_<name>, libFuzzer with ASan and UBSan;
#   the test build: bin/replay_<name> (replay_main.cpp feeds it every file of fuzz/corpus/<name>), run
#   by CTest as tst_fuzz_replay_<name>, so a crash found once stays fixed without a second compiler.
# A target aborts when an input breaks a property the parser promises (a round trip, a bound), so the
# fuzzer finds wrong answers as well as crashes.
function(reachstim_add_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "LIBRARIES" ${ARGN})
  set(source ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${name}.cpp)
  if(REACHSTIM_FUZZ)
    set(target fuzz_${name})
    add_executable(${target} ${source})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    set(target replay_${name})
    add_executable(${target} ${source} ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp)
    add_test(NAME tst_fuzz_replay_${name} COMMAND ${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    set_tests_properties(tst_fuzz_replay_${name} PROPERTIES LABELS unit TIMEOUT 120
                         ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  endif()
  target_link_libraries(${target} PRIVATE ${ARG_LIBRARIES})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  set_target_properties(${target} PROPERTIES AUTOMOC OFF)
endfunction()

reachstim_add_fuzz_target(calibration_json LIBRARIES reachstim_bedside_files)
reachstim_add_fuzz_target(task_definition LIBRARIES reachstim_tasks_io)
reachstim_add_fuzz_target(numeric_csv LIBRARIES reachstim_cli_lib)
reachstim_add_fuzz_target(exoboard_frames LIBRARIES reachstim::exoboard_core)
reachstim_add_fuzz_target(sm1_encoder LIBRARIES reachstim::sciencemode1)
reachstim_add_fuzz_target(sm1_device LIBRARIES reachstim::sciencemode1)
reachstim_add_fuzz_target(sm2_frames LIBRARIES reachstim::sciencemode2)
reachstim_add_fuzz_target(sm4_frames LIBRARIES reachstim::sciencemode4)
reachstim_add_fuzz_target(link_datagram LIBRARIES reachstim_link_codec)
reachstim_add_fuzz_target(pupil_surface LIBRARIES reachstim::pupil_codec)
reachstim_add_fuzz_target(camera_markers LIBRARIES reachstim::camera)
reachstim_add_fuzz_target(db_rows LIBRARIES reachstim_reports reachstim_storage)
