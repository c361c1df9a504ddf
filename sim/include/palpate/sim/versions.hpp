#pragma once
// The versions a run is made with, for its record.

#include <string>

namespace palpate::sim {

struct LibraryVersions {
  std::string palpate;
  /// btGetVersion(): major·100 + minor (325 for 3.25).
  int bullet = 0;
  std::string eigen;
};

/// Those of this build.
[[nodiscard]] LibraryVersions library_versions();

}  // namespace palpate::sim
