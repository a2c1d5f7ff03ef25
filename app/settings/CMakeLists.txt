# The clinician application's preferences: one typed schema over QSettings (STYLE.md item 12).
add_library(reachstim_settings STATIC
  app_settings.cpp
)
add_library(reachstim::settings ALIAS reachstim_settings)
target_include_directories(reachstim_settings PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_settings PUBLIC Qt6::Core)
