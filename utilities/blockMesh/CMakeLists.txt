froude_add_tool(blockMesh SOURCES main.cpp LIBS froude::core)
