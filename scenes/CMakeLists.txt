# ldtrack_scenes: the indoor scene library (MJCF geometry, materials, lights, floor plans).
ldtrack_add_library(ldtrack_scenes
  conference_floor_scene.cpp
  corridor_scene.cpp
  furniture.cpp
  furniture_room_scene.cpp
  lobby_scene.cpp
  mjcf_shapes.cpp
  office_scene.cpp
  poster_room_scene.cpp
  scene_registry.cpp)
target_link_libraries(ldtrack_scenes PUBLIC ldtrack_common)
