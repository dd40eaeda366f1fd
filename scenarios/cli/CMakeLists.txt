# the ldtrack binary: a thin CLI11 front end over the libraries
add_executable(ldtrack main.cpp)
target_compile_options(ldtrack PRIVATE ${LDTRACK_WARNINGS})
target_link_libraries(ldtrack PRIVATE ldtrack_common CLI11::CLI11)
