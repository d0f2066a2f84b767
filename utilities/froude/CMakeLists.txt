# The umbrella command: `froude <tool> ...` runs froude-<tool> from the same directory.
add_executable(froude main.cpp)
target_link_libraries(froude PRIVATE froude_warnings)
install(TARGETS froude RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
