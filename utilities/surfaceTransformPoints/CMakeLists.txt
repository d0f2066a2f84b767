froude_add_tool(surfaceTransformPoints SOURCES main.cpp LIBS froude::core)
