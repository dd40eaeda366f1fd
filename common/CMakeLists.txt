# ldtrack_common: small utilities every layer uses (atomic files, progress bars, errors, text parsing).
ldtrack_add_library(ldtrack_common
  atomic_file.cpp
  progress_bar.cpp
  text.cpp
  config_fields.cpp)
target_link_libraries(ldtrack_common PUBLIC Threads::Threads)

# ldtrack_line_chart: the one line chart (loss curves, tuning and occlusion plots); OpenCV, so it
# is a library of its own and ldtrack_common stays free of it.
ldtrack_add_library(ldtrack_line_chart line_chart.cpp)
target_link_libraries(ldtrack_line_chart PUBLIC ldtrack_common opencv_core opencv_imgproc opencv_imgcodecs)
