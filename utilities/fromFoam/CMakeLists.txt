froude_add_tool(fromFoam SOURCES main.cpp LIBS froude::core)
