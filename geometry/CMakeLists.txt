# Mesh algorithms shared by sim, objects and evaluate, and the primitive
# shapes of robot links. CGAL appears only in this module's .cpp files.
add_library(palpate_geometry
  src/primitive_shape.cpp
  src/mesh_validity.cpp
  src/mesh_boolean.cpp
  src/mesh_remeshing.cpp
  src/planar_triangulation.cpp
  src/coplanar_merge.cpp
  src/surface_distance.cpp
  src/ray_cast.cpp
)
target_include_directories(palpate_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(palpate_geometry PUBLIC palpate_core Eigen3::Eigen PRIVATE CGAL::CGAL)
