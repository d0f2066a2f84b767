froude_add_tool(reconstructPar SOURCES main.cpp LIBS froude::core)
