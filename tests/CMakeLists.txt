include(GoogleTest)
add_subdirectory(rcss)
