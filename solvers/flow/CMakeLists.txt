froude_add_tool(flow SOURCES main.cpp LIBS froude::core froude::overset froude::ship)
