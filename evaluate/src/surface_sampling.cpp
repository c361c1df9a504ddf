#include "palpate/evaluate/surface_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace palpate::evaluate {
namespace {

/// Uniform in [0, 1) from the top 53 bits; unlike std::uniform_real_distribution
/// its output is the same with every standard library.
double uniform_unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace

SurfaceSamples sample_surface_uniformly(const core::TriangleMesh& mesh, Eigen::Index count, std::uint64_t seed) {
  if (count < 0) throw std::invalid_argument("sample_surface_uniformly: count must be >= 0");
  const Eigen::VectorXd areas = core::face_areas(mesh);
  std::vector<double> cumulative_area(static_cast<std::size_t>(areas.size()));
  double total_area = 0.0;
  for (Eigen::Index f = 0; f < areas.size(); ++f) {
    total_area += areas[f];
    cumulative_area[static_cast<std::size_t>(f)] = total_area;
  }
  if (!(total_area > 0.0)) throw std::invalid_argument("sample_surface_uniformly: the mesh has no area");

  std::mt19937_64 rng(seed);
  // Draw the faces first, then order the draws by face with a counting sort:
  // the points come out grouped by face without an O(N log N) sort.
  std::vector<int> drawn_face(static_cast<std::size_t>(count));
  std::vector<Eigen::Index> per_face(static_cast<std::size_t>(areas.size()) + 1, 0);
  for (int& face : drawn_face) {
    const double u = uniform_unit(rng) * total_area;
    const auto it = std::upper_bound(cumulative_area.begin(), cumulative_area.end(), u);
    // u < total_area, so `it` is a real face unless rounding lands on the end.
    face = static_cast<int>(std::min<std::ptrdiff_t>(it - cumulative_area.begin(), areas.size() - 1));
    while (areas[face] <= 0.0) --face;  // only reachable through that rounding
    ++per_face[static_cast<std::size_t>(face) + 1];
  }
  for (std::size_t f = 1; f < per_face.size(); ++f) per_face[f] += per_face[f - 1];

  SurfaceSamples samples;
  samples.points.resize(count, 3);
  samples.normals.resize(count, 3);
  samples.faces.resize(count);
  for (const int face : drawn_face) samples.faces[per_face[static_cast<std::size_t>(face)]++] = face;

  const Eigen::MatrixX3d normals = core::face_normals(mesh);
  for (Eigen::Index i = 0; i < count; ++i) {
    const int face = samples.faces[i];
    const Eigen::Vector3d a = mesh.vertices.row(mesh.faces(face, 0));
    const Eigen::Vector3d b = mesh.vertices.row(mesh.faces(face, 1));
    const Eigen::Vector3d c = mesh.vertices.row(mesh.faces(face, 2));
    // Square-root warping makes (r1, r2) uniform over the triangle's area.
    const double r1 = std::sqrt(uniform_unit(rng));
    const double r2 = uniform_unit(rng);
    samples.points.row(i) = ((1.0 - r1) * a + r1 * (1.0 - r2) * b + r1 * r2 * c).transpose();
    samples.normals.row(i) = normals.row(face);
  }
  return samples;
}

}  // namespace palpate::evaluate
