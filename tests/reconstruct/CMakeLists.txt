# Surface reconstruction (against the committed objects, hence palpate_evaluate
# for their ground truth and the metrics) and occupancy.
palpate_test(surface_reconstruction_test.cpp palpate_reconstruct)
target_link_libraries(surface_reconstruction_test PRIVATE palpate_evaluate)
palpate_test(occupancy_test.cpp palpate_reconstruct)
palpate_test(sparse_cloud_test.cpp palpate_reconstruct)
target_link_libraries(sparse_cloud_test PRIVATE palpate_evaluate)
