froude_add_tool(snappyHexMesh SOURCES main.cpp snappy_settings.cpp castellation.cpp snapping.cpp mesh_motion.cpp layers.cpp level0_edge.cpp LIBS froude::core)
