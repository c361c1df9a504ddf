// One 1 ms physics step of palpate's world (Bullet's btMultiBody) beside
// MuJoCo's (Debian's libmujoco-dev; this bench is built only where it is
// found) on the same input: the arm + hand of the shipped URDFs (n = 23),
// written for MuJoCo from the same RobotModel (bodies, hinge joints with
// their limits and damping, inertias, primitive collision shapes); the same
// flat wall before the finger pads; the same torques each step, computed by
// palpate's dynamics at each engine's own state: gravity compensation, the
// arm held by a joint PD, and 0.5 N Jᵀ pushes on the distal phalanx and tip
// of index, middle and ring toward the wall (none: no pushes, the wall
// 2 cm away). Robot links collide with the wall only, in both.
//
// Only the engine's step is timed (manual time, the thread's CPU time): the
// control is the same code for both. The counters: "links" the mean number of robot links
// touching the wall per step, "points" the mean number of contact points.
// Each engine runs with its own defaults beside palpate's time step:
// palpate's WorldOptions (PGS, 10 iterations, the compliant skin), MuJoCo's
// (Newton, up to 100 iterations, soft contacts, Euler integration).
// Run with --benchmark_repetitions=5 --benchmark_report_aggregates_only and
// read the medians; docs/NOTES.md keeps the figures.

#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "palpate/sim/multibody_dynamics.hpp"
#include "palpate/sim/world.hpp"
#include "sim_bench_robots.hpp"
#include "wall_push.hpp"

namespace {

using namespace palpate;
using palpate::bench::arm_with_hand;
using palpate::bench::Push;
using palpate::bench::WallPush;

constexpr double kTimeStep_s = 1e-3;

/// This thread's CPU time, s: the step's own cost, whatever else the machine runs.
double thread_cpu_s() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

std::string vec(const Eigen::Vector3d& v) {
  std::ostringstream text;
  text.precision(17);
  text << v.x() << ' ' << v.y() << ' ' << v.z();
  return text.str();
}

/// MuJoCo's quaternion order, w x y z.
std::string quat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  std::ostringstream text;
  text.precision(17);
  text << q.w() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z();
  return text.str();
}

/// The <geom> of one primitive collision shape; robot geoms collide with the
/// wall's only (contype 2 meets conaffinity 2, never 1).
std::string geom(const sim::CollisionShape& shape) {
  std::ostringstream text;
  text.precision(17);
  text << "<geom contype=\"2\" conaffinity=\"1\" friction=\"1 0.005 0.0001\" pos=\"" << vec(shape.T_link_shape.translation())
       << "\" quat=\"" << quat(shape.T_link_shape.linear()) << "\" ";
  if (const auto* box = std::get_if<geometry::Box>(&shape.geometry))
    text << "type=\"box\" size=\"" << vec(0.5 * box->size_m) << "\"/>";
  else if (const auto* cylinder = std::get_if<geometry::Cylinder>(&shape.geometry))
    text << "type=\"cylinder\" size=\"" << cylinder->radius_m << ' ' << 0.5 * cylinder->length_m << "\"/>";
  else if (const auto* sphere = std::get_if<geometry::Sphere>(&shape.geometry))
    text << "type=\"sphere\" size=\"" << sphere->radius_m << "\"/>";
  else
    throw std::runtime_error("mujoco_peer_bench: mesh collision shapes are not written");
  return text.str();
}

/// The body of link `link` and its subtree.
void write_body(const sim::RobotModel& robot, int link, std::ostringstream& xml) {
  const sim::LinkInfo& info = robot.links[link];
  xml << "<body name=\"" << info.name << "\"";
  if (link > 0) {
    const sim::JointInfo& joint = robot.joints[link - 1];
    xml << " pos=\"" << vec(joint.T_parent_child_zero.translation()) << "\" quat=\""
        << quat(joint.T_parent_child_zero.linear()) << "\">";
    if (joint.type == sim::JointType::revolute)
      xml << "<joint name=\"" << joint.name << "\" type=\"hinge\" limited=\"true\" axis=\"" << vec(joint.axis) << "\" range=\""
          << joint.lower_rad << ' ' << joint.upper_rad << "\" damping=\"" << joint.damping_N_m_s << "\"/>";
  } else {
    xml << ">";
  }
  const sim::LinkInertia& inertia = info.inertia;
  if (inertia.mass_kg > 0.0) {
    const Eigen::Matrix3d& I = inertia.inertia_link_kg_m2;
    xml << "<inertial pos=\"" << vec(inertia.com_link_m) << "\" mass=\"" << inertia.mass_kg << "\" fullinertia=\""
        << I(0, 0) << ' ' << I(1, 1) << ' ' << I(2, 2) << ' ' << I(0, 1) << ' ' << I(0, 2) << ' ' << I(1, 2)
        << "\"/>";
  }
  for (const sim::CollisionShape& shape : info.collisions) xml << geom(shape);
  for (int child = link + 1; child < robot.num_links(); ++child)
    if (robot.links[child].parent == link) write_body(robot, child, xml);
  xml << "</body>";
}

/// The wall: a box whose face toward the fingers lies wall_m off the palm
/// along its pad side (palm x), across the fingers.
struct Wall {
  Eigen::Isometry3d T_world_box = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size_m = Eigen::Vector3d(0.02, 0.16, 0.20);
};

std::string mjcf(const sim::RobotModel& robot, const Wall& wall) {
  std::ostringstream xml;
  xml.precision(17);
  xml << "<mujoco model=\"palpate\"><compiler angle=\"radian\" inertiafromgeom=\"false\"/>"
      << "<option timestep=\"" << kTimeStep_s << "\" gravity=\"0 0 -9.81\"/><worldbody>"
      << "<geom name=\"wall\" type=\"box\" contype=\"1\" conaffinity=\"2\" friction=\"1 0.005 0.0001\" pos=\""
      << vec(wall.T_world_box.translation()) << "\" quat=\"" << quat(wall.T_world_box.linear()) << "\" size=\""
      << vec(0.5 * wall.size_m) << "\"/>";
  write_body(robot, 0, xml);
  xml << "</worldbody></mujoco>";
  return xml.str();
}

/// The torques both engines get (WallPush, through the hand's columns of Jᵀ),
/// computed by palpate's dynamics at the engine's state.
class Torques {
 public:
  Torques(const sim::RobotModel& robot, const Eigen::VectorXd& q_hold, std::vector<Push> pushes)
      : dynamics_(robot, Eigen::Isometry3d::Identity(), sim::WorldOptions{}.gravity_m_s2),
        push_(std::move(pushes), q_hold, 7, false) {}

  void compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot, Eigen::VectorXd& tau) {
    dynamics_.set_state(q, qdot);
    push_.compute(dynamics_, {}, 0.0, tau);
  }

 private:
  sim::MultibodyDynamics dynamics_;
  WallPush push_;
};

/// The scene of both engines: the posture, the wall, the pushes.
struct Scene {
  explicit Scene(bool pressed) : robot(arm_with_hand()), q(Eigen::VectorXd::Zero(robot.num_dofs())) {
    q[7 + 12] = 0.9;  // thumb rotated in, away from the wall
    sim::MultibodyDynamics dynamics(robot, Eigen::Isometry3d::Identity(), sim::WorldOptions{}.gravity_m_s2);
    dynamics.set_state(q, Eigen::VectorXd::Zero(q.size()));
    const Eigen::Isometry3d T_world_palm = dynamics.link_pose(*robot.find_link("palm"));
    const Eigen::Vector3d pad_side = T_world_palm.linear().col(0);
    // The tips' pads stand 12 mm off the palm's plane; the wall 2 mm beyond
    // them (pressed) or 20 mm (none), its middle over the fingers.
    const double face_m = 0.012 + (pressed ? 0.002 : 0.020);
    wall.T_world_box = T_world_palm;
    wall.T_world_box.translation() += T_world_palm.linear() * Eigen::Vector3d(face_m + 0.5 * wall.size_m.x(), 0, 0.1);
    if (pressed)
      for (const char* finger : {"index", "middle", "ring"})
        for (const char* part : {"_link_3", "_tip"})
          pushes.push_back({*robot.find_link(std::string(finger) + part), pad_side});
  }
  const sim::RobotModel& robot;
  Eigen::VectorXd q;
  Wall wall;
  std::vector<Push> pushes;
};

constexpr int kSettleSteps = 1500;

void BM_BulletStep(benchmark::State& state) {
  const Scene scene(state.range(0) != 0);
  sim::World world(scene.robot, Eigen::Isometry3d::Identity(), sim::WorldOptions{});
  world.add_static_box(scene.wall.T_world_box, scene.wall.size_m);
  world.set_state(scene.q, Eigen::VectorXd::Zero(scene.q.size()));
  Torques torques(scene.robot, scene.q, scene.pushes);
  Eigen::VectorXd tau(scene.q.size());
  for (int k = 0; k < kSettleSteps; ++k) {
    torques.compute(world.q(), world.qdot(), tau);
    world.step(tau);
  }
  // The same robot held the same way: with no push, it stays where it was set.
  state.counters["settled_moved_rad"] = (world.q() - scene.q).cwiseAbs().maxCoeff();
  std::vector<sim::LinkContactPoint> points;
  double links = 0.0, num_points = 0.0, steps = 0.0;
  for (auto _ : state) {
    torques.compute(world.q(), world.qdot(), tau);
    const double start_s = thread_cpu_s();
    world.step(tau);
    state.SetIterationTime(thread_cpu_s() - start_s);
    world.contact_points(points);
    std::set<int> touching;
    for (const sim::LinkContactPoint& point : points)
      if (point.impulse_N_s > 0.0) {
        touching.insert(point.link);
        num_points += 1.0;
      }
    links += static_cast<double>(touching.size());
    steps += 1.0;
  }
  state.counters["links"] = links / steps;
  state.counters["points"] = num_points / steps;
}

struct MujocoModel {
  explicit MujocoModel(const std::string& xml) {
    char error[1000] = "";
    // The model is read from memory (mjVFS holds thousands of file slots: on the heap).
    const auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    if (mj_makeEmptyFileVFS(vfs.get(), "palpate.xml", static_cast<int>(xml.size())) != 0)
      throw std::runtime_error("mujoco_peer_bench: cannot make the model file");
    const int file = mj_findFileVFS(vfs.get(), "palpate.xml");
    std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs->filedata[file]));
    model = mj_loadXML("palpate.xml", vfs.get(), error, sizeof error);
    mj_deleteVFS(vfs.get());
    if (model == nullptr) throw std::runtime_error(std::string("mujoco_peer_bench: ") + error);
    data = mj_makeData(model);
  }
  ~MujocoModel() {
    mj_deleteData(data);
    mj_deleteModel(model);
  }
  MujocoModel(const MujocoModel&) = delete;
  MujocoModel& operator=(const MujocoModel&) = delete;
  mjModel* model = nullptr;
  mjData* data = nullptr;
};

void BM_MujocoStep(benchmark::State& state) {
  const Scene scene(state.range(0) != 0);
  MujocoModel mujoco(mjcf(scene.robot, scene.wall));
  mjModel* m = mujoco.model;
  mjData* d = mujoco.data;
  // palpate's q index → MuJoCo's qpos / qvel addresses, by joint name.
  const int n = static_cast<int>(scene.q.size());
  std::vector<int> qpos(n), qvel(n);
  for (int dof = 0; dof < n; ++dof) {
    const int joint = mj_name2id(m, mjOBJ_JOINT, scene.robot.dof_joint(dof).name.c_str());
    if (joint < 0) throw std::runtime_error("mujoco_peer_bench: no joint " + scene.robot.dof_joint(dof).name);
    qpos[dof] = m->jnt_qposadr[joint];
    qvel[dof] = m->jnt_dofadr[joint];
  }
  if (m->nv != n) throw std::runtime_error("mujoco_peer_bench: the model has other joints than palpate's");
  for (int dof = 0; dof < n; ++dof) d->qpos[qpos[dof]] = scene.q[dof];
  mj_forward(m, d);
  Torques torques(scene.robot, scene.q, scene.pushes);
  Eigen::VectorXd q(n), qdot(n), tau(n);
  const auto control = [&] {
    for (int dof = 0; dof < n; ++dof) {
      q[dof] = d->qpos[qpos[dof]];
      qdot[dof] = d->qvel[qvel[dof]];
    }
    torques.compute(q, qdot, tau);
    for (int dof = 0; dof < n; ++dof) d->qfrc_applied[qvel[dof]] = tau[dof];
  };
  for (int k = 0; k < kSettleSteps; ++k) {
    control();
    mj_step(m, d);
  }
  double moved_rad = 0.0;
  for (int dof = 0; dof < n; ++dof) moved_rad = std::max(moved_rad, std::abs(d->qpos[qpos[dof]] - scene.q[dof]));
  state.counters["settled_moved_rad"] = moved_rad;
  double links = 0.0, num_points = 0.0, steps = 0.0;
  for (auto _ : state) {
    control();
    const double start_s = thread_cpu_s();
    mj_step(m, d);
    state.SetIterationTime(thread_cpu_s() - start_s);
    std::set<int> touching;
    for (int c = 0; c < d->ncon; ++c) {
      if (d->contact[c].dist > 0.0) continue;
      const int robot_geom = d->contact[c].geom1 == 0 ? d->contact[c].geom2 : d->contact[c].geom1;
      touching.insert(m->geom_bodyid[robot_geom]);
      num_points += 1.0;
    }
    links += static_cast<double>(touching.size());
    steps += 1.0;
  }
  state.counters["links"] = links / steps;
  state.counters["points"] = num_points / steps;
}

// Argument: 1 with the six pushes onto the wall, 0 with none.
BENCHMARK(BM_BulletStep)->Arg(0)->Arg(1)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MujocoStep)->Arg(0)->Arg(1)->UseManualTime()->Unit(benchmark::kMicrosecond);

}  // namespace
