#pragma once
// URDF → RobotModel through urdfdom, with the checks a simulation needs.
//
// Supported: revolute and fixed joints; box, cylinder, sphere and mesh
// collision geometry (meshes through core::read_mesh; relative file names and
// file:// URIs resolve against the URDF's folder). Links are ordered depth
// first from the root, children in the order their joints appear in the file,
// so q follows the file's joint order within each chain.
//
// Tactile skin, a palpate extension that urdfdom ignores:
//   <robot ...> <palpate tactile="all"/> ...       every link is tactile
//   <link name="x"> <palpate tactile="false"/> ... this link overrides it
// Without a robot-level element no link is tactile.
//
// Every problem throws core::InputError naming the file (and the line for XML
// errors) and the offending link or joint: malformed XML; no <robot>; what
// urdfdom rejects (e.g. a revolute joint without <limit>); an unsupported
// joint type or mimic joint; an empty range (lower ≥ upper) or an effort
// limit ≤ 0; negative damping or friction; an <inertial> whose mass is not
// positive or whose inertia is not a physical one (not positive definite, or
// breaking the triangle inequality); a massless link moved by a revolute
// joint (massless frames may only hang on fixed joints); a non-positive shape
// size; a missing or unreadable mesh.

#include <filesystem>
#include <string>

#include "palpate/sim/robot_model.hpp"

namespace palpate::sim {

/// Reads and checks the URDF file at `file`.
[[nodiscard]] RobotModel load_urdf(const std::filesystem::path& file);

/// Parses URDF text. `source` names it in messages, and its folder is where
/// relative mesh file names resolve.
[[nodiscard]] RobotModel parse_urdf(const std::string& urdf_xml, const std::filesystem::path& source);

}  // namespace palpate::sim
