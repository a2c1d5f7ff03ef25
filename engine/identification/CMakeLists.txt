# Second-order ARX models of the shoulder (paper eq. 7) and their identification by instrumental variables.
reachstim_engine_library(identification SOURCES arx_model.cpp arx_identification.cpp)
