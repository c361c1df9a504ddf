# Ground-truth objects: solids of revolution, the committed data/objects/
# files and their generator, the synthetic raster scan.
palpate_test(surface_of_revolution_test.cpp palpate_objects)
palpate_test(objects_test.cpp palpate_objects)
palpate_test(exposed_region_test.cpp palpate_objects)
target_link_libraries(objects_test PRIVATE palpate_geometry palpate_evaluate)
palpate_test(objects_generation_test.cpp palpate_objects LABELS slow)
palpate_test(synthetic_scan_test.cpp palpate_objects)
target_link_libraries(synthetic_scan_test PRIVATE palpate_evaluate)
