froude_add_tool(refineMesh SOURCES main.cpp LIBS froude::core)
