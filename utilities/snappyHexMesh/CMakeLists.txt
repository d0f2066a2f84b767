froude_add_tool(snappyHexMesh SOURCES main.cpp snappy_settings.cpp castellation.cpp snapping.cpp mesh_motion.cpp layers.cpp layer_patch.cpp layer_shrink.cpp level0_edge.cpp LIBS froude::core)
