#include "palpate/geometry/primitive_shape.hpp"

#include <cmath>

namespace palpate::geometry {
namespace {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

}  // namespace

Eigen::Vector3d half_extents(const PrimitiveShape& shape) {
  return std::visit(Overloaded{[](const Box& box) -> Eigen::Vector3d { return box.size_m / 2.0; },
                               [](const Cylinder& cylinder) -> Eigen::Vector3d {
                                 return {cylinder.radius_m, cylinder.radius_m, cylinder.length_m / 2.0};
                               },
                               [](const Sphere& sphere) -> Eigen::Vector3d {
                                 return Eigen::Vector3d::Constant(sphere.radius_m);
                               }},
                    shape);
}

bool contains(const PrimitiveShape& shape, const Eigen::Vector3d& p_shape) {
  return std::visit(Overloaded{[&](const Box& box) { return (p_shape.cwiseAbs().array() <= (box.size_m / 2.0).array()).all(); },
                               [&](const Cylinder& cylinder) {
                                 return p_shape.head<2>().squaredNorm() <= cylinder.radius_m * cylinder.radius_m &&
                                        std::abs(p_shape.z()) <= cylinder.length_m / 2.0;
                               },
                               [&](const Sphere& sphere) { return p_shape.squaredNorm() <= sphere.radius_m * sphere.radius_m; }},
                    shape);
}

}  // namespace palpate::geometry
