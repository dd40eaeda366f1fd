ldtrack_add_test(common_test SOURCES atomic_file_test.cpp text_test.cpp LIBS ldtrack_common)
