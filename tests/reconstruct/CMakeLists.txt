# Surface reconstruction (against the committed objects, hence palpate_evaluate
# for their ground truth and the metrics) and occupancy.
# Dense clouds of 20,000 points through CGAL: seconds each, too slow under the sanitizers.
palpate_test(surface_reconstruction_test.cpp palpate_reconstruct LABELS slow)
target_link_libraries(surface_reconstruction_test PRIVATE palpate_evaluate palpate_objects)
palpate_test(occupancy_test.cpp palpate_reconstruct)
palpate_test(sparse_cloud_test.cpp palpate_reconstruct)
target_link_libraries(sparse_cloud_test PRIVATE palpate_evaluate palpate_objects)
# Poisson trimmed to open patches (a band inside cup1, cup4's noisy inside): about a second each.
palpate_test(poisson_test.cpp palpate_reconstruct LABELS slow)
target_link_libraries(poisson_test PRIVATE palpate_evaluate palpate_objects)
