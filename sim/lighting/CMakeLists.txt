# ldtrack_lighting: the per-scenario lighting schedule (steps, ramps, flicker, presets).
ldtrack_add_library(ldtrack_lighting lighting_schedule.cpp)
target_link_libraries(ldtrack_lighting PUBLIC ldtrack_scenes ldtrack_common)
