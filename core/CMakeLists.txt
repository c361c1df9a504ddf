add_library(palpate_core
  src/input_error.cpp
  src/input_file.cpp
  src/yaml_keys.cpp
  src/option_check.cpp
  src/utf8_text.cpp
  src/temporary_paths.cpp
  src/atomic_file.cpp
  src/triangle_mesh.cpp
  src/mesh_io.cpp
  src/ground_truth.cpp
  src/tactile_cloud.cpp
  src/cloud_io_pcd.cpp
  src/ply_format.cpp
  src/cloud_io_ply.cpp
  src/welded_mesh_builder.cpp
  src/mesh_io_ply.cpp
  src/mesh_io_obj.cpp
  src/mesh_io_stl.cpp
  src/mesh_io_off.cpp
  src/cloud_io.cpp
  src/tactile_cloud_recorder.cpp
  src/time_series_recorder.cpp
)
target_include_directories(palpate_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(palpate_core PUBLIC Eigen3::Eigen PRIVATE assimp::assimp yaml-cpp)
