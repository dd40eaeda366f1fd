# ldtrack_camera_model: sensor effects on rendered images (auto-exposure, gain noise, motion blur, JPEG).
ldtrack_add_library(ldtrack_camera_model camera_model.cpp)
target_link_libraries(ldtrack_camera_model PUBLIC ldtrack_common ${OpenCV_LIBS})
target_include_directories(ldtrack_camera_model SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
