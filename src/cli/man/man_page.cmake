# Writes imp's man page with help2man: the NAME, SYNOPSIS and OPTIONS come from
# `imp --help` and `imp --version`, the COMMANDS section from each subcommand's own
# --help, and the rest from sections.h2m. Run as
#   cmake -DIMP=path/to/imp -DHELP2MAN=path/to/help2man -DSECTIONS=sections.h2m -DOUT=imp.1 -P man_page.cmake
execute_process(COMMAND ${IMP} --help OUTPUT_VARIABLE overview RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "`imp --help` failed")
endif()
string(REGEX MATCH "Subcommands:\n(.*)" listing "${overview}")
string(REGEX MATCHALL "\n  ([a-z]+) " names "\n${CMAKE_MATCH_1}")

set(include "[COMMANDS]\n")
foreach(entry IN LISTS names)
  string(STRIP "${entry}" name)
  execute_process(COMMAND ${IMP} ${name} --help OUTPUT_VARIABLE help RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "`imp ${name} --help` failed")
  endif()
  # roff: a leading dot or quote would start a request, and backslashes escape.
  string(REPLACE "\\" "\\e" help "${help}")
  string(REGEX REPLACE "\n([.'])" "\n\\\\&\\1" help "\n${help}")
  string(APPEND include ".SS imp ${name}\n.nf\n${help}\n.fi\n")
endforeach()
file(READ ${SECTIONS} sections)
file(WRITE ${OUT}.h2m "${include}\n${sections}")
execute_process(COMMAND ${HELP2MAN} --no-info --section=1 --name=an\ implicit-modeling\ language
                        --include=${OUT}.h2m --output=${OUT} ${IMP}
                RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "help2man failed")
endif()
