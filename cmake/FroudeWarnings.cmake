# Warning flags shared by every Froude target (STYLE.md section 16).
add_library(froude_warnings INTERFACE)
target_compile_options(froude_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
if(FROUDE_WERROR)
    target_compile_options(froude_warnings INTERFACE -Werror)
endif()
# GCC 12 reports false -Wrestrict positives inside std::string at -O3 (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(froude_warnings INTERFACE -Wno-restrict)
endif()
