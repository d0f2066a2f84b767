froude_add_tool(help SOURCES main.cpp LIBS froude::core froude::vof)
