froude_add_tool(gmshToFoam SOURCES main.cpp LIBS froude::core)
