# Metrics (coverage, accuracy, mesh comparison).
palpate_test(surface_sampling_test.cpp palpate_evaluate)
palpate_test(point_index_test.cpp palpate_evaluate)
palpate_test(earliest_time_index_test.cpp palpate_evaluate)
palpate_test(accuracy_test.cpp palpate_evaluate)
palpate_test(coverage_test.cpp palpate_evaluate)
palpate_test(mesh_comparison_test.cpp palpate_evaluate)
palpate_test(evaluation_test.cpp palpate_evaluate)

# Bump localization.
palpate_test(bump_test.cpp palpate_evaluate)
target_link_libraries(bump_test PRIVATE palpate_objects)
palpate_test(bump_noise_test.cpp palpate_evaluate)
