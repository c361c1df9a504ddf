# Metrics (coverage, accuracy, mesh comparison) and ground-truth metadata.
palpate_test(ground_truth_test.cpp palpate_evaluate)
palpate_test(surface_sampling_test.cpp palpate_evaluate)
palpate_test(point_index_test.cpp palpate_evaluate)
palpate_test(earliest_time_index_test.cpp palpate_evaluate)
palpate_test(surface_distance_test.cpp palpate_evaluate)
palpate_test(accuracy_test.cpp palpate_evaluate)
palpate_test(coverage_test.cpp palpate_evaluate)
palpate_test(mesh_comparison_test.cpp palpate_evaluate)
palpate_test(evaluation_test.cpp palpate_evaluate)
palpate_test(run_object_pose_test.cpp palpate_evaluate)
target_include_directories(run_object_pose_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
palpate_test(run_scoring_test.cpp palpate_evaluate)
target_include_directories(run_scoring_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)

# Bump localization and the synthetic raster scan.
palpate_test(bump_test.cpp palpate_evaluate)
palpate_test(synthetic_scan_test.cpp palpate_evaluate)

# Ground-truth objects: validity checks, booleans, solids of revolution, the
# committed data/objects/ files and their generator.
palpate_test(mesh_validity_test.cpp palpate_evaluate)
palpate_test(mesh_boolean_test.cpp palpate_evaluate)
palpate_test(surface_of_revolution_test.cpp palpate_evaluate)
palpate_test(objects_test.cpp palpate_evaluate)
palpate_test(objects_generation_test.cpp palpate_evaluate LABELS slow)

# Tables of exploration runs (palpate report).
palpate_test(experiment_table_test.cpp palpate_evaluate)
target_include_directories(experiment_table_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
