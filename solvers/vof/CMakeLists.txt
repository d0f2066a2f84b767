froude_add_tool(vof SOURCES main.cpp LIBS froude::vof froude::overset froude::ship)
