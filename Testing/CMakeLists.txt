add_subdirectory(Core)
add_subdirectory(Cxx)
add_subdirectory(Install)
add_subdirectory(Python)
