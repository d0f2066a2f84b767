froude_add_tool(topoSet SOURCES main.cpp LIBS froude::core)
