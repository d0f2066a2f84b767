froude_add_tool(setFields SOURCES main.cpp LIBS froude::core)
