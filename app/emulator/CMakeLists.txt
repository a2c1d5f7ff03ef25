#The virtual patient behind the real protocols, for `reachstim - cli emulate` (patient_emulator.h).No Qt:
#the device sides it runs(SM1 device, exoskeleton board) are the Qt - free parts of devices /.
add_library(reachstim_emulator STATIC patient_emulator.cpp)
    target_include_directories(reachstim_emulator PUBLIC ${PROJECT_SOURCE_DIR})
        target_link_libraries(reachstim_emulator PUBLIC reachstim::sim reachstim::sciencemode1
                                  reachstim::exoboard_core reachstim::pseudo_terminal)
            set_target_properties(reachstim_emulator PROPERTIES AUTOMOC OFF)
