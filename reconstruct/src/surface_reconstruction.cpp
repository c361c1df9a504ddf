// The reconstruction pipeline: preprocessing, then the chosen method, timed.

#include "palpate/reconstruct/surface_reconstruction.hpp"

#include <array>
#include <chrono>
#include <utility>

#include "palpate/core/input_error.hpp"

namespace palpate::reconstruct {
namespace {

constexpr std::array<std::pair<SurfaceMethod, std::string_view>, 4> kMethodNames{{
    {SurfaceMethod::poisson, "poisson"},
    {SurfaceMethod::alpha_wrap, "alpha-wrap"},
    {SurfaceMethod::advancing_front, "afsr"},
    {SurfaceMethod::greedy_projection, "gp3"},
}};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

std::string_view method_name(SurfaceMethod method) {
  for (const auto& [m, name] : kMethodNames) {
    if (m == method) return name;
  }
  return "unknown";
}

SurfaceMethod parse_method(const std::string& name) {
  std::string names;
  for (const auto& [method, method_text] : kMethodNames) {
    if (name == method_text) return method;
    names.append(names.empty() ? "" : ", ").append(method_text);
  }
  throw core::InputError(std::string("--method"), "unknown method '" + name + "' (one of: " + names + ")");
}

bool method_needs_normals(SurfaceMethod method) {
  return method == SurfaceMethod::poisson || method == SurfaceMethod::greedy_projection;
}

void SurfaceReconstructionOptions::validate() const {
  preprocess.validate();
  switch (method) {
    case SurfaceMethod::poisson: poisson.validate(); break;
    case SurfaceMethod::alpha_wrap: alpha_wrap.validate(); break;
    case SurfaceMethod::advancing_front: advancing_front.validate(); break;
    case SurfaceMethod::greedy_projection: greedy_projection.validate(); break;
  }
}

SurfaceReconstruction reconstruct_surface(const core::TactileCloud& cloud, const SurfaceReconstructionOptions& options,
                                          const std::string& source) {
  options.validate();
  SurfaceReconstruction result;
  result.input_points = static_cast<Eigen::Index>(cloud.size());

  const auto start = std::chrono::steady_clock::now();
  const OrientedPoints points = preprocess(cloud, options.preprocess, method_needs_normals(options.method), source);
  result.preprocess_s = seconds_since(start);
  result.points_used = points.size();
  result.had_normals = points.has_normals();
  result.estimated_normals = points.normals_estimated;

  const auto method_start = std::chrono::steady_clock::now();
  switch (options.method) {
    case SurfaceMethod::poisson: result.mesh = reconstruct_poisson(points, options.poisson); break;
    case SurfaceMethod::alpha_wrap: result.mesh = reconstruct_alpha_wrap(points, options.alpha_wrap); break;
    case SurfaceMethod::advancing_front:
      result.mesh = reconstruct_advancing_front(points, options.advancing_front);
      break;
    case SurfaceMethod::greedy_projection:
      result.mesh = reconstruct_greedy_projection(points, options.greedy_projection);
      break;
  }
  result.method_s = seconds_since(method_start);
  return result;
}

}  // namespace palpate::reconstruct
