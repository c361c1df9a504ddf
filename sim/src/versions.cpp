#include "palpate/sim/versions.hpp"

#include <LinearMath/btScalar.h>

#include <Eigen/Core>

namespace palpate::sim {

LibraryVersions library_versions() {
  return {.palpate = PALPATE_VERSION,
          .bullet = btGetVersion(),
          .eigen = std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                   std::to_string(EIGEN_MINOR_VERSION)};
}

}  // namespace palpate::sim
