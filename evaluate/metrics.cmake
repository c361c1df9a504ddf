# Metrics against ground truth (coverage, accuracy, mesh comparison) and the
# ground-truth metadata they read.
target_sources(palpate_evaluate PRIVATE
  src/ground_truth.cpp
  src/run_object_pose.cpp
  src/surface_sampling.cpp
  src/point_index.cpp
  src/earliest_time_index.cpp
  src/surface_distance.cpp
  src/distance_summary.cpp
  src/accuracy.cpp
  src/coverage.cpp
  src/mesh_comparison.cpp
  src/metrics_report.cpp
  src/evaluation.cpp
  src/run_scoring.cpp
)
