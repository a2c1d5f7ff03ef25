# Writes a gzipped man page from an executable's own --help texts, so the page never drifts from the
# program: the hand-written NAME/DESCRIPTION/FILES text in resources/man/<name>.roff, then the usage the
# program prints. For reachstim-cli also every command's own `--help`. Run in script mode:
#   cmake -DEXE=path -DNAME=reachstim-cli -DSOURCE=resources/man/reachstim-cli.roff -DVERSION=0.1.0
#         -DOUT=build/man/reachstim-cli.1.gz -P cmake/man_page.cmake
set(ENV{QT_QPA_PLATFORM} offscreen)  # the GUI's --help needs no display
set(ENV{LANGUAGE} en)
set(ENV{LC_ALL} C.UTF-8)

function(help_text out)
  execute_process(COMMAND ${EXE} ${ARGN} OUTPUT_VARIABLE text ERROR_QUIET RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${EXE} ${ARGN} exited with ${rc}")
  endif()
  # roff: a backslash is \e; a line starting with . or ' would be a request.
  string(REPLACE "\\" "\\e" text "${text}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

file(READ ${SOURCE} page)
string(TIMESTAMP year "%Y" UTC)
set(page ".TH ${NAME} 1 \"${year}\" \"ReachStim ${VERSION}\" \"ReachStim manual\"\n${page}")
if(NAME STREQUAL "reachstim-cli")
  help_text(usage help)
  string(APPEND page ".SH COMMANDS\n.nf\n${usage}.fi\n")
  string(REGEX MATCHALL "\n  [a-z]+ " names "${usage}")
  foreach(name ${names})
    string(STRIP "${name}" name)
    if(NOT name STREQUAL "help")
      help_text(text ${name} --help)
      string(APPEND page ".SS ${name}\n.nf\n${text}.fi\n")
    endif()
  endforeach()
else()
  help_text(usage --help)
  string(APPEND page ".SH OPTIONS\n.nf\n${usage}.fi\n")
endif()
if(NAME STREQUAL "reachstim")
  string(APPEND page ".SH SEE ALSO\n.BR reachstim-cli (1)\n")
else()
  string(APPEND page ".SH SEE ALSO\n.BR reachstim (1)\n")
endif()
get_filename_component(dir ${OUT} DIRECTORY)
get_filename_component(plain ${OUT} NAME_WLE)
file(MAKE_DIRECTORY ${dir})
file(WRITE ${dir}/${plain} "${page}")
file(ARCHIVE_CREATE OUTPUT ${OUT} PATHS ${dir}/${plain} FORMAT raw COMPRESSION GZip)
