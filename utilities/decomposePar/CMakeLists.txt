froude_add_tool(decomposePar SOURCES main.cpp LIBS froude::core)
