# The ground-truth objects of data/objects/ (palpate objects): generators,
# their catalog, and the synthetic raster scan of data/examples/.
add_library(palpate_objects
  src/surface_of_revolution.cpp
  src/primitive_meshes.cpp
  src/generated_object.cpp
  src/table_bump.cpp
  src/sphere_union.cpp
  src/cups.cpp
  src/vacuum_robot.cpp
  src/mailbox.cpp
  src/generate_objects.cpp
  src/synthetic_scan.cpp
)
target_include_directories(palpate_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(palpate_objects PUBLIC palpate_core palpate_geometry)
