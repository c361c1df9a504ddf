#pragma once
// The ground-truth objects of data/objects/ and the parameters they are built
// with: the thesis' experiments, sized for an Allegro-size hand (about 0.1 m
// across the fingers). `palpate objects` regenerates them from here.

#include <string>
#include <vector>

#include "palpate/objects/cups.hpp"
#include "palpate/objects/generated_object.hpp"
#include "palpate/objects/mailbox.hpp"
#include "palpate/objects/sphere_union.hpp"
#include "palpate/objects/table_bump.hpp"
#include "palpate/objects/vacuum_robot.hpp"

namespace palpate::objects {

/// table-bump, spheres, cup1, cup2, cup3, cup4, vacuum-robot, mailbox, and the
/// everyday cups cup-080, cup-090, mug-100, cup-110, cup-120.
[[nodiscard]] std::vector<std::string> object_names();

/// Catalog parameters of each object.
[[nodiscard]] TableBumpParams table_bump_params();
[[nodiscard]] SphereUnionParams spheres_params();
/// `number` 1…4 (cylinder, tapered, bowl, waisted); std::invalid_argument otherwise.
[[nodiscard]] CupParams cup_params(int number);
/// The everyday cups, by name: inner diameters 0.08–0.12 m, straight or
/// tapered, mug-100 with a handle (the force-regulation scenes of Exp 2).
struct EverydayCup {
  std::string name;
  CupParams params;
};
[[nodiscard]] std::vector<EverydayCup> everyday_cups();
[[nodiscard]] VacuumRobotParams vacuum_robot_params();
[[nodiscard]] MailboxParams mailbox_params();

/// Builds the object called `name` with its catalog parameters. Deterministic:
/// the same name gives the same object bit for bit. Throws
/// std::invalid_argument for a name not in object_names().
[[nodiscard]] GeneratedObject generate_object(const std::string& name);

}  // namespace palpate::objects
