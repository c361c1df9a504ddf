#include "palpate/sim/urdf_loader.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <mutex>
#include <sstream>

#include "palpate/core/input_error.hpp"
#include "palpate/core/mesh_io.hpp"
#include "palpate/core/text_file.hpp"
#include "palpate/core/utf8_text.hpp"

namespace palpate::sim {
namespace {

std::string number(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

/// urdfdom reports problems through console_bridge's global log and returns
/// null; this handler keeps the first error for the exception message and
/// silences the rest (a library must not print).
class FirstErrorHandler final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error.empty()) first_error = text;
  }
  std::string first_error;
};

urdf::ModelInterfaceSharedPtr parse_with_urdfdom(const std::string& urdf_xml, const std::filesystem::path& source) {
  // console_bridge's handler is process-wide.
  static std::mutex mutex;
  const std::lock_guard lock(mutex);
  FirstErrorHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  std::string exception_text;
  try {
    model = urdf::parseURDF(urdf_xml);
  } catch (const std::exception& e) {
    exception_text = e.what();
  }
  console_bridge::restorePreviousOutputHandler();
  if (model) return model;
  const std::string& why = !handler.first_error.empty() ? handler.first_error : exception_text;
  throw core::InputError(source, "not a valid URDF: " + (why.empty() ? std::string("urdfdom rejected it") : why));
}

/// What urdfdom does not keep: the document order of joints and palpate's
/// <palpate tactile="..."/> elements.
struct XmlExtras {
  std::map<std::string, int> joint_order;
  bool tactile_default = false;
  std::map<std::string, bool> tactile_by_link;
};

bool parse_tactile(const TiXmlElement& element, const char* allowed_true, const char* allowed_false,
                   const std::filesystem::path& source) {
  const char* value = element.Attribute("tactile");
  if (value != nullptr && std::string(value) == allowed_true) return true;
  if (value != nullptr && std::string(value) == allowed_false) return false;
  throw core::InputError(source, element.Row(),
                         std::string("<palpate tactile=...> must be \"") + allowed_true + "\" or \"" + allowed_false +
                             "\", got \"" + (value ? value : "") + "\"");
}

/// The joints must make a tree. urdfdom links each joint's parent link to
/// its child by shared pointers before it looks for the root, so a loop both
/// passes through or fails there and, either way, keeps its links alive for
/// ever: loops are refused here, before urdfdom sees them.
void require_tree(const TiXmlElement& robot, const std::filesystem::path& source) {
  std::map<std::string, std::pair<std::string, std::string>> parent_of;  // child link → (joint, parent link)
  for (const TiXmlElement* joint = robot.FirstChildElement("joint"); joint != nullptr;
       joint = joint->NextSiblingElement("joint")) {
    const TiXmlElement* parent = joint->FirstChildElement("parent");
    const TiXmlElement* child = joint->FirstChildElement("child");
    const char* name = joint->Attribute("name");
    if (parent == nullptr || child == nullptr || name == nullptr || parent->Attribute("link") == nullptr ||
        child->Attribute("link") == nullptr)
      continue;  // urdfdom names what is missing
    const auto [it, inserted] = parent_of.emplace(child->Attribute("link"), std::pair{name, parent->Attribute("link")});
    if (!inserted)
      throw core::InputError(source, "link '" + it->first + "' is the child of two joints, '" + it->second.first +
                                         "' and '" + name + "' (a URDF must be a tree)");
  }
  std::set<std::string> below_a_root;  // links whose ancestors are known to end at a root
  for (const auto& [link, joint] : parent_of) {
    std::set<std::string> path;
    std::string at = link;
    while (!below_a_root.contains(at)) {
      if (!path.insert(at).second)
        throw core::InputError(source, "joint '" + parent_of.at(at).first + "' closes a loop: link '" + at +
                                           "' is its own ancestor (a URDF must be a tree)");
      const auto up = parent_of.find(at);
      if (up == parent_of.end()) break;
      at = up->second.second;
    }
    below_a_root.insert(path.begin(), path.end());
  }
}

XmlExtras read_xml_extras(const std::string& urdf_xml, const std::filesystem::path& source) {
  TiXmlDocument document;
  document.Parse(urdf_xml.c_str());
  if (document.Error()) throw core::InputError(source, document.ErrorRow(), std::string("XML error: ") + document.ErrorDesc());
  const TiXmlElement* robot = document.FirstChildElement("robot");
  if (robot == nullptr) throw core::InputError(source, "no <robot> element");
  XmlExtras extras;
  for (const TiXmlElement* joint = robot->FirstChildElement("joint"); joint != nullptr;
       joint = joint->NextSiblingElement("joint")) {
    if (const char* name = joint->Attribute("name")) extras.joint_order.emplace(name, static_cast<int>(extras.joint_order.size()));
  }
  require_tree(*robot, source);
  if (const TiXmlElement* skin = robot->FirstChildElement("palpate")) extras.tactile_default = parse_tactile(*skin, "all", "none", source);
  for (const TiXmlElement* link = robot->FirstChildElement("link"); link != nullptr;
       link = link->NextSiblingElement("link")) {
    const TiXmlElement* skin = link->FirstChildElement("palpate");
    const char* name = link->Attribute("name");
    if (skin != nullptr && name != nullptr) extras.tactile_by_link[name] = parse_tactile(*skin, "true", "false", source);
  }
  return extras;
}

Eigen::Vector3d to_eigen(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

Eigen::Isometry3d to_eigen(const urdf::Pose& pose) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  T.translation() = to_eigen(pose.position);
  return T;
}

class UrdfConverter {
 public:
  UrdfConverter(const urdf::ModelInterface& urdf, XmlExtras extras, std::filesystem::path source)
      : urdf_(urdf), extras_(std::move(extras)), source_(std::move(source)) {}

  RobotModel convert() {
    model_.name = urdf_.getName();
    model_.source = source_.string();
    const urdf::LinkConstSharedPtr root = urdf_.getRoot();
    if (!root) throw core::InputError(source_, "no root link");
    add_links_from(*root);
    return std::move(model_);
  }

 private:
  [[noreturn]] void fail(const std::string& message) const { throw core::InputError(source_, message); }

  /// Depth first, children in document order, without recursion: a long
  /// chain must not exhaust the stack (require_tree has refused loops).
  void add_links_from(const urdf::Link& root) {
    struct Pending {
      const urdf::Link* link;
      int parent;
      const urdf::Joint* joint;
    };
    std::vector<Pending> stack{{&root, -1, nullptr}};
    while (!stack.empty()) {
      const Pending next = stack.back();
      stack.pop_back();
      const int index = add_link(*next.link, next.parent, next.joint);
      std::vector<urdf::JointSharedPtr> children = next.link->child_joints;
      std::sort(children.begin(), children.end(), [this](const auto& a, const auto& b) {
        return extras_.joint_order.at(a->name) > extras_.joint_order.at(b->name);  // reversed: popped in order
      });
      for (const urdf::JointSharedPtr& joint : children) {
        const urdf::LinkConstSharedPtr child = urdf_.getLink(joint->child_link_name);
        if (!child) fail("joint '" + joint->name + "': no child link '" + joint->child_link_name + "'");
        stack.push_back({child.get(), index, joint.get()});
      }
    }
  }

  int add_link(const urdf::Link& link, int parent, const urdf::Joint* parent_joint) {
    const int index = model_.num_links();
    LinkInfo info;
    info.name = link.name;
    info.parent = parent;
    info.inertia = inertia_of(link);
    const auto tactile = extras_.tactile_by_link.find(link.name);
    info.tactile = tactile != extras_.tactile_by_link.end() ? tactile->second : extras_.tactile_default;
    for (const urdf::CollisionSharedPtr& collision : link.collision_array)
      if (collision && collision->geometry) info.collisions.push_back(shape_of(link.name, *collision));
    model_.links.push_back(std::move(info));
    if (parent_joint != nullptr) model_.joints.push_back(joint_of(*parent_joint, parent, index));
    return index;
  }

  LinkInertia inertia_of(const urdf::Link& link) const {
    LinkInertia inertia;
    if (!link.inertial) return inertia;
    const urdf::Inertial& in = *link.inertial;
    const std::string where = "link '" + link.name + "': ";
    if (!(in.mass > 0.0) || !std::isfinite(in.mass))
      fail(where + "mass must be positive, got " + number(in.mass) + " (omit <inertial> for a massless frame)");
    Eigen::Matrix3d I_inertial;
    I_inertial << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    if (!I_inertial.allFinite()) fail(where + "inertia is not finite");
    const Eigen::Vector3d principal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I_inertial).eigenvalues();
    if (!(principal.minCoeff() > 0.0)) fail(where + "inertia is not positive definite");
    // Principal moments of a rigid body obey I1 + I2 ≥ I3 (ascending order).
    if (principal[0] + principal[1] < principal[2] * (1.0 - 1e-9)) fail(where + "inertia breaks the triangle inequality");
    const Eigen::Isometry3d T_link_inertial = to_eigen(in.origin);
    inertia.mass_kg = in.mass;
    inertia.com_link_m = T_link_inertial.translation();
    inertia.inertia_link_kg_m2 = T_link_inertial.linear() * I_inertial * T_link_inertial.linear().transpose();
    return inertia;
  }

  CollisionShape shape_of(const std::string& link_name, const urdf::Collision& collision) const {
    const std::string where = "link '" + link_name + "': collision ";
    CollisionShape shape;
    shape.T_link_shape = to_eigen(collision.origin);
    const urdf::Geometry& urdf_geometry = *collision.geometry;
    auto require_positive = [&](double value, const char* what) {
      if (!(value > 0.0) || !std::isfinite(value)) fail(where + what + " must be positive, got " + number(value));
    };
    switch (urdf_geometry.type) {
      case urdf::Geometry::BOX: {
        const auto& box = static_cast<const urdf::Box&>(urdf_geometry);
        require_positive(box.dim.x, "box size x");
        require_positive(box.dim.y, "box size y");
        require_positive(box.dim.z, "box size z");
        shape.geometry = geometry::Box{to_eigen(box.dim)};
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cylinder = static_cast<const urdf::Cylinder&>(urdf_geometry);
        require_positive(cylinder.radius, "cylinder radius");
        require_positive(cylinder.length, "cylinder length");
        shape.geometry = geometry::Cylinder{cylinder.radius, cylinder.length};
        break;
      }
      case urdf::Geometry::SPHERE: {
        const auto& sphere = static_cast<const urdf::Sphere&>(urdf_geometry);
        require_positive(sphere.radius, "sphere radius");
        shape.geometry = geometry::Sphere{sphere.radius};
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& mesh = static_cast<const urdf::Mesh&>(urdf_geometry);
        require_positive(mesh.scale.x, "mesh scale x");
        require_positive(mesh.scale.y, "mesh scale y");
        require_positive(mesh.scale.z, "mesh scale z");
        MeshGeometry mesh_geometry;
        mesh_geometry.file = mesh_path(where, mesh.filename);
        try {
          mesh_geometry.mesh = core::read_mesh(mesh_geometry.file);
        } catch (const core::InputError& e) {
          fail(where + "mesh: " + e.what());
        }
        mesh_geometry.mesh.vertices = mesh_geometry.mesh.vertices * to_eigen(mesh.scale).asDiagonal();
        shape.geometry = std::move(mesh_geometry);
        break;
      }
    }
    return shape;
  }

  std::filesystem::path mesh_path(const std::string& where, const std::string& filename) const {
    static const std::string file_scheme = "file://";
    if (filename.rfind("package://", 0) == 0)
      fail(where + "mesh '" + filename + "': package:// URIs are not supported; use a path relative to the URDF");
    std::filesystem::path path =
        filename.rfind(file_scheme, 0) == 0 ? filename.substr(file_scheme.size()) : filename;
    if (path.is_relative()) path = source_.parent_path() / path;
    return path;
  }

  JointInfo joint_of(const urdf::Joint& joint, int parent, int child) {
    const std::string where = "joint '" + joint.name + "': ";
    JointInfo info;
    info.name = joint.name;
    info.parent_link = parent;
    info.child_link = child;
    info.T_parent_child_zero = to_eigen(joint.parent_to_joint_origin_transform);
    if (joint.mimic) fail(where + "mimic joints are not supported");
    switch (joint.type) {
      case urdf::Joint::FIXED:
        info.type = JointType::fixed;
        return info;
      case urdf::Joint::REVOLUTE:
        break;
      case urdf::Joint::CONTINUOUS:
        fail(where + "type continuous is not supported: palpate's joints need limits (use revolute with <limit>)");
      default:
        fail(where + "only revolute and fixed joints are supported");
    }
    info.type = JointType::revolute;
    info.dof = model_.num_dofs();
    model_.dof_joints.push_back(static_cast<int>(model_.joints.size()));
    const Eigen::Vector3d axis = to_eigen(joint.axis);
    if (!(axis.norm() > 0.0)) fail(where + "axis is zero");
    info.axis = axis.normalized();
    // urdfdom insists on <limit> for revolute joints, but lower and upper default to 0.
    if (!joint.limits) fail(where + "needs <limit lower=... upper=... effort=... velocity=...>");
    const urdf::JointLimits& limits = *joint.limits;
    if (!(limits.lower < limits.upper))
      fail(where + "needs limits with lower < upper, got lower " + number(limits.lower) + " and upper " +
           number(limits.upper));
    if (!(limits.effort > 0.0)) fail(where + "effort limit must be positive, got " + number(limits.effort));
    if (limits.velocity < 0.0) fail(where + "velocity limit must be ≥ 0, got " + number(limits.velocity));
    info.lower_rad = limits.lower;
    info.upper_rad = limits.upper;
    info.effort_N_m = limits.effort;
    info.velocity_rad_s = limits.velocity;
    if (joint.dynamics) {
      if (joint.dynamics->damping < 0.0) fail(where + "damping must be ≥ 0, got " + number(joint.dynamics->damping));
      if (joint.dynamics->friction < 0.0) fail(where + "friction must be ≥ 0, got " + number(joint.dynamics->friction));
      info.damping_N_m_s = joint.dynamics->damping;
      info.friction_N_m = joint.dynamics->friction;
    }
    // A revolute joint must move something with inertia (Bullet would
    // otherwise divide by zero, silently giving the joint no motion).
    if (!(model_.links[child].inertia.mass_kg > 0.0))
      fail("link '" + model_.links[child].name + "' is moved by joint '" + joint.name +
           "' and needs a positive mass (<inertial><mass value=.../>)");
    return info;
  }

  const urdf::ModelInterface& urdf_;
  XmlExtras extras_;
  std::filesystem::path source_;
  RobotModel model_;
};

}  // namespace

RobotModel parse_urdf(const std::string& urdf_xml, const std::filesystem::path& source) {
  core::require_utf8_text(urdf_xml, source);
  XmlExtras extras = read_xml_extras(urdf_xml, source);
  const urdf::ModelInterfaceSharedPtr urdf = parse_with_urdfdom(urdf_xml, source);
  return UrdfConverter(*urdf, std::move(extras), source).convert();
}

RobotModel load_urdf(const std::filesystem::path& file) {
  return parse_urdf(core::read_text_file(file, "URDF"), file);
}

}  // namespace palpate::sim
