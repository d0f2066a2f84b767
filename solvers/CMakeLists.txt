# One folder per solver executable (a main.cpp of about a page; the algorithms live in the libraries).
add_subdirectory(flow)
add_subdirectory(vof)
