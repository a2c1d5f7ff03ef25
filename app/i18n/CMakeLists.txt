# The translations of both programs (app/i18n/language.h): Qt Core only, so reachstim-cli can load them too.
add_library(reachstim_i18n STATIC language.cpp)
target_include_directories(reachstim_i18n PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(reachstim_i18n PUBLIC Qt6::Core)

# German and Italian, embedded at :/i18n/reachstim_<lang>.qm. The build only runs lrelease;
# scripts/update-translations.sh (or `ninja update_translations`) refreshes the .ts files.
file(GLOB_RECURSE reachstim_tr_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/app/*.cpp
     ${PROJECT_SOURCE_DIR}/app/*.h ${PROJECT_SOURCE_DIR}/widgets/*.cpp ${PROJECT_SOURCE_DIR}/widgets/*.h)
qt_add_translations(reachstim_i18n
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/reachstim_de.ts ${PROJECT_SOURCE_DIR}/translations/reachstim_it.ts
  SOURCES ${reachstim_tr_sources}
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}
  LUPDATE_OPTIONS -no-obsolete -locations none
  RESOURCE_PREFIX /i18n)
