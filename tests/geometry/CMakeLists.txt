# Mesh algorithms: validity checks, booleans, the coplanar merge, surface distance.
palpate_test(mesh_validity_test.cpp palpate_geometry)
palpate_test(mesh_boolean_test.cpp palpate_geometry)
palpate_test(coplanar_merge_test.cpp palpate_geometry)
palpate_test(surface_distance_test.cpp palpate_geometry)
target_include_directories(surface_distance_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
