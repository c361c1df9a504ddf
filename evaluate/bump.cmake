# Bump localization (palpate bump).
target_sources(palpate_evaluate PRIVATE
  src/bump.cpp
  src/bump_report.cpp
  src/bump_files.cpp
  src/bump/supporting_plane.cpp
  src/bump/raised_samples.cpp
  src/bump/in_plane_clusters.cpp
  src/bump/cap_fit.cpp
)
