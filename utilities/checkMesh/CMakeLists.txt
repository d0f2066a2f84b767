froude_add_tool(checkMesh SOURCES main.cpp LIBS froude::core)
