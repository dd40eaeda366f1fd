# ldtrack_crowd: crowd motion (social forces, scripted behaviours), pure C++ without MuJoCo.
ldtrack_add_library(ldtrack_crowd
  agent_state.cpp
  floor_geometry.cpp
  nav_grid.cpp
  neighbour_grid.cpp
  social_force.cpp
  agent_spawn.cpp
  agent_script.cpp)
target_link_libraries(ldtrack_crowd PUBLIC ldtrack_scenes ldtrack_common Eigen3::Eigen)
