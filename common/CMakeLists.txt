# ldtrack_common: small utilities every layer uses (atomic files, progress bars, errors, text parsing).
ldtrack_add_library(ldtrack_common
  atomic_file.cpp
  progress_bar.cpp
  text.cpp)
target_link_libraries(ldtrack_common PUBLIC Threads::Threads)
