#include <stdexcept>
#include <vector>

#include "palpate/objects/object_catalog.hpp"

namespace palpate::objects {

std::vector<std::string> object_names() {
  return {"table-bump", "spheres", "cup1",    "cup2",    "cup3",    "cup4",   "vacuum-robot",
          "mailbox",    "cup-080", "cup-090", "mug-100", "cup-110", "cup-120"};
}

TableBumpParams table_bump_params() { return {}; }

SphereUnionParams spheres_params() { return {}; }

// Cup sizes, from the Allegro-like hand entering fingers first along the
// axis, slightly bent (0.25 rad at each flexion joint; data/scenes/exp2-*):
// its index and ring tips then reach 79 mm from the axis (the palm 12 mm off
// it, toward the fingers' backs), the middle tip 52 mm, and the row of
// fingers is 134 mm wide. Inner diameters of 150–158 mm at the rim let the
// row enter past the rounded rim and are narrower than the tips' rest span,
// so that the compliant baselines touch the walls too (the thesis' baselines
// made 2–3 contacts).
CupParams cup_params(int number) {
  CupParams cup;
  switch (number) {
    case 1:
      cup.shape = CupShape::cylinder;
      cup.rim_inner_diameter_m = 0.150;
      cup.depth_m = 0.110;
      break;
    case 2:
      cup.shape = CupShape::tapered;
      // 0.158 m, not 0.160: that once met a bug of assimp's PLY reader,
      // which palpate no longer uses for PLY; kept so that cup2 stays the
      // object the runs and tables were made on.
      cup.rim_inner_diameter_m = 0.158;
      cup.bottom_inner_diameter_m = 0.120;
      cup.depth_m = 0.110;
      break;
    case 3:
      cup.shape = CupShape::bowl;
      cup.rim_inner_diameter_m = 0.150;
      cup.foot_diameter_m = 0.080;
      cup.depth_m = 0.110;
      break;
    case 4:
      cup.shape = CupShape::waisted;
      cup.rim_inner_diameter_m = 0.155;
      cup.waist_inner_diameter_m = 0.135;
      cup.depth_m = 0.115;
      break;
    default:
      throw std::invalid_argument("cup_params: cup number " + std::to_string(number) + " is not 1, 2, 3 or 4");
  }
  return cup;
}

// Everyday cups and mugs, 0.08–0.12 m inside: narrower than the hand's
// finger row at rest, so the hand must close it to enter. Ceramic walls
// (6 mm) and depths of a coffee cup or a mug.
std::vector<EverydayCup> everyday_cups() {
  std::vector<EverydayCup> cups;
  const auto add = [&](const char* name, CupShape shape, double rim_m, double bottom_m, double depth_m) {
    CupParams cup;
    cup.shape = shape;
    cup.rim_inner_diameter_m = rim_m;
    cup.bottom_inner_diameter_m = bottom_m;
    cup.depth_m = depth_m;
    cup.wall_m = 0.006;
    cups.push_back({name, cup});
  };
  add("cup-080", CupShape::cylinder, 0.080, 0.0, 0.085);
  add("cup-090", CupShape::tapered, 0.090, 0.070, 0.090);
  add("mug-100", CupShape::cylinder, 0.100, 0.0, 0.095);
  cups.back().params.handle_thickness_m = 0.010;
  add("cup-110", CupShape::cylinder, 0.110, 0.0, 0.100);
  add("cup-120", CupShape::tapered, 0.120, 0.095, 0.100);
  return cups;
}

VacuumRobotParams vacuum_robot_params() { return {}; }

MailboxParams mailbox_params() { return {}; }

GeneratedObject generate_object(const std::string& name) {
  if (name == "table-bump") return build_table_bump(table_bump_params());
  if (name == "spheres") return build_sphere_union(spheres_params());
  for (int number = 1; number <= 4; ++number) {
    const std::string cup = "cup" + std::to_string(number);
    if (name == cup) return build_cup(cup_params(number), cup);
  }
  for (const EverydayCup& cup : everyday_cups())
    if (name == cup.name) return build_cup(cup.params, cup.name);
  if (name == "vacuum-robot") return build_vacuum_robot(vacuum_robot_params());
  if (name == "mailbox") return build_mailbox(mailbox_params());
  std::string known;
  for (const std::string& n : object_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("generate_object: unknown object '" + name + "' (known: " + known + ")");
}

}  // namespace palpate::objects
