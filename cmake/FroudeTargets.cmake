# froude_add_tool(<name> SOURCES ... LIBS ...): an executable installed as froude-<name>, which the
# umbrella command `froude <name>` dispatches to.
function(froude_add_tool name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
    set(target froude-${name})
    add_executable(${target} ${ARG_SOURCES})
    target_link_libraries(${target} PRIVATE ${ARG_LIBS} froude_warnings)
    install(TARGETS ${target} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()
