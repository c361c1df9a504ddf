#include "cap_fit.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <numbers>

namespace palpate::evaluate::bump_detail {
namespace {

constexpr int kMaxIterations = 100;
// Steps shorter than this (m, all parameters are lengths) end the fit.
constexpr double kStepTolerance_m = 1e-9;
constexpr double kInitialDamping = 1e-3;

using Parameters = Eigen::Vector4d;  // center u, center v, height, radius

RaisedCosineCap to_cap(const Parameters& x) { return {{x[0], x[1]}, x[2], x[3]}; }

double sinc(double s) { return std::abs(s) < 1e-8 ? 1.0 : std::sin(s) / s; }

double sum_of_squares(const std::vector<Eigen::Vector2d>& uv, const std::vector<double>& height_m,
                      const RaisedCosineCap& cap) {
  double sum = 0.0;
  for (std::size_t i = 0; i < uv.size(); ++i) {
    const double e = height_m[i] - cap_height(cap, uv[i]);
    sum += e * e;
  }
  return sum;
}

}  // namespace

double cap_height(const RaisedCosineCap& cap, const Eigen::Vector2d& uv) {
  const double r = (uv - cap.center).norm();
  if (r >= cap.radius_m) return 0.0;
  return 0.5 * cap.height_m * (1.0 + std::cos(std::numbers::pi * r / cap.radius_m));
}

RaisedCosineCap fit_raised_cosine_cap(const std::vector<Eigen::Vector2d>& uv, const std::vector<double>& height_m,
                                      const RaisedCosineCap& initial) {
  using std::numbers::pi;
  Parameters x(initial.center.x(), initial.center.y(), initial.height_m, initial.radius_m);
  double cost = sum_of_squares(uv, height_m, to_cap(x));
  double damping = kInitialDamping;

  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    // Normal equations of the residuals e = h − model, with J = ∂model/∂x.
    Eigen::Matrix4d jtj = Eigen::Matrix4d::Zero();
    Eigen::Vector4d jte = Eigen::Vector4d::Zero();
    const double height = x[2];
    const double radius = x[3];
    for (std::size_t i = 0; i < uv.size(); ++i) {
      const Eigen::Vector2d d = uv[i] - Eigen::Vector2d(x[0], x[1]);
      const double r = d.norm();
      if (r >= radius) continue;  // the flat plane around the cap: no gradient
      const double s = pi * r / radius;
      const double model = 0.5 * height * (1.0 + std::cos(s));
      // ∂r/∂center = −d / r; sin(s)/r is written with sinc to stay finite at r = 0.
      const double radial = 0.5 * height * (pi / radius) * (pi / radius) * sinc(s);
      Eigen::Vector4d j;
      j << radial * d.x(), radial * d.y(), 0.5 * (1.0 + std::cos(s)),
          0.5 * height * std::sin(s) * pi * r / (radius * radius);
      jtj += j * j.transpose();
      jte += j * (height_m[i] - model);
    }

    bool improved = false;
    Eigen::Vector4d step = Eigen::Vector4d::Zero();
    while (!improved && damping < 1e12) {
      Eigen::Matrix4d damped = jtj;
      damped.diagonal() += damping * jtj.diagonal().cwiseMax(1e-12);
      step = damped.ldlt().solve(jte);
      const Parameters candidate = x + step;
      if (step.allFinite() && candidate[2] > 0.0 && candidate[3] > 0.0) {
        const double candidate_cost = sum_of_squares(uv, height_m, to_cap(candidate));
        if (candidate_cost < cost) {
          x = candidate;
          cost = candidate_cost;
          damping = std::max(damping / 3.0, 1e-12);
          improved = true;
          continue;
        }
      }
      damping *= 4.0;
    }
    if (!improved || step.norm() < kStepTolerance_m) break;
  }
  return to_cap(x);
}

}  // namespace palpate::evaluate::bump_detail
