# Metrics against ground truth (coverage, accuracy, mesh comparison).
target_sources(palpate_evaluate PRIVATE
  src/run_object_pose.cpp
  src/surface_sampling.cpp
  src/point_index.cpp
  src/earliest_time_index.cpp
  src/distance_summary.cpp
  src/accuracy.cpp
  src/coverage.cpp
  src/mesh_comparison.cpp
  src/metrics_report.cpp
  src/evaluation.cpp
)
