target_sources(palpate_evaluate PRIVATE
  src/objects/mesh_validity.cpp
  src/objects/mesh_boolean.cpp
  src/objects/mesh_remeshing.cpp
  src/objects/surface_of_revolution.cpp
  src/objects/planar_triangulation.cpp
  src/objects/primitive_meshes.cpp
  src/objects/generated_object.cpp
  src/objects/table_bump.cpp
  src/objects/sphere_union.cpp
  src/objects/cups.cpp
  src/objects/vacuum_robot.cpp
  src/objects/mailbox.cpp
  src/objects/generate_objects.cpp
)
