froude_add_tool(surfaceFeatureExtract SOURCES main.cpp LIBS froude::core)
