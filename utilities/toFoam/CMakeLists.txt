froude_add_tool(toFoam SOURCES main.cpp LIBS froude::core)
