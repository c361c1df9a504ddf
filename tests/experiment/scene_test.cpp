// Scene files: a full scene reads into its fields; unknown keys, wrong types
// and missing keys are errors naming the file, the line and the key.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>

#include "palpate/core/input_error.hpp"
#include "palpate/experiment/scene.hpp"

namespace palpate::experiment {
namespace {

const std::filesystem::path kSource = std::filesystem::path(PALPATE_DATA_DIR) / "test-scene.yaml";

constexpr const char* kScene = R"(name: cup-test
robot:
  arm: robots/lwr.urdf
  mount_link: lwr_link_7
  hand: robots/allegro.urdf
  mount: {xyz: [0, 0, 0.01], rpy: [0, 0, 1.5707963267948966]}
initial_posture:
  lwr_a2: 0.6
  thumb_joint_0: 0.0
object:
  mesh: objects/cup1.ply
  pose: {xyz: [0.5, 0, 0]}
sensor:
  tactile_links: [index_tip, thumb_tip]
  force_threshold_N: 0.02
  force_noise_N: 0.01
controller:
  name: active
  parameters: {f_d: 0.5, lambda: 0.04}
references:
  - {xyz: [0.5, 0.1, 0.3]}
  - {rpy: [3.141592653589793, 0, 0], until_touching: [index_link_0, ring_link_0]}
duration_s: 12.5
seed: 42
)";

/// kScene with the line starting with `old_line` replaced by `new_line` (or removed when empty).
std::string edited(const std::string& old_line, const std::string& new_line) {
  std::string text = kScene;
  const auto at = text.find(old_line);
  EXPECT_NE(at, std::string::npos) << old_line;
  const auto end = text.find('\n', at);
  text.replace(at, end - at + (new_line.empty() ? 1 : 0), new_line);
  return text;
}

TEST(Scene, ReadsEveryField) {
  const Scene scene = parse_scene(kScene, kSource);
  EXPECT_EQ(scene.name, "cup-test");
  EXPECT_EQ(scene.hand_urdf, kSource.parent_path() / "robots/allegro.urdf");
  EXPECT_EQ(scene.mount_link, "lwr_link_7");
  EXPECT_TRUE(scene.T_mount_hand.translation().isApprox(Eigen::Vector3d(0, 0, 0.01)));
  EXPECT_TRUE(scene.T_mount_hand.linear().col(0).isApprox(Eigen::Vector3d(0, 1, 0), 1e-12));
  EXPECT_EQ(scene.initial_posture_rad.at("lwr_a2"), 0.6);
  EXPECT_EQ(scene.object_mesh.filename(), "cup1.ply");
  EXPECT_EQ(scene.T_world_object.translation().x(), 0.5);
  EXPECT_EQ(scene.tactile_links, (std::vector<std::string>{"index_tip", "thumb_tip"}));
  EXPECT_EQ(scene.sensor.force_threshold_N, 0.02);
  EXPECT_EQ(scene.sensor.force_noise_N, 0.01);
  EXPECT_EQ(scene.sensor.position_noise_m, 0.0);
  EXPECT_EQ(scene.skin_stiffness_N_m, sim::WorldOptions{}.skin_stiffness_N_m);
  EXPECT_EQ(scene.controller, "active");
  EXPECT_EQ(scene.controller_parameters.at("lambda"), "0.04");
  ASSERT_EQ(scene.references.size(), 2u);
  EXPECT_TRUE(scene.references[1].T_world_palm.linear().col(1).isApprox(Eigen::Vector3d(0, -1, 0), 1e-12));
  EXPECT_TRUE(scene.references[0].until_touching.empty());
  EXPECT_EQ(scene.references[1].until_touching, (std::vector<std::string>{"index_link_0", "ring_link_0"}));
  EXPECT_EQ(scene.duration_s, 12.5);
  EXPECT_EQ(scene.seed, 42u);
}

TEST(Scene, BuildsTheRobotWithItsTactileLinksAndPosture) {
  const Scene scene = parse_scene(kScene, kSource);
  const sim::RobotModel robot = build_scene_robot(scene);
  EXPECT_EQ(robot.num_dofs(), 23);
  int tactile = 0;
  for (const sim::LinkInfo& link : robot.links) tactile += link.tactile;
  EXPECT_EQ(tactile, 2);
  EXPECT_TRUE(robot.links[*robot.find_link("thumb_tip")].tactile);
  // A joint the scene leaves out starts at 0, clamped into its range; one it
  // names outside its range is refused.
  Scene unlisted = scene;
  unlisted.initial_posture_rad.erase("thumb_joint_0");
  const Eigen::VectorXd q = initial_posture(unlisted, robot);
  EXPECT_EQ(q[1], 0.6);
  EXPECT_EQ(q[7 + 12], robot.dof_joint(7 + 12).lower_rad);
  EXPECT_THAT([&] { (void)initial_posture(scene, robot); },
              ::testing::ThrowsMessage<core::InputError>(
                  ::testing::HasSubstr("initial_posture.thumb_joint_0: 0 rad is outside the joint's range")));

  Scene wrong = scene;
  wrong.tactile_links = {"index_tip", "sixth_finger"};
  EXPECT_THAT([&] { (void)build_scene_robot(wrong); },
              ::testing::ThrowsMessage<core::InputError>(::testing::HasSubstr("sixth_finger")));
  wrong = scene;
  wrong.initial_posture_rad["elbow"] = 1.0;
  EXPECT_THAT([&] { (void)initial_posture(wrong, robot); },
              ::testing::ThrowsMessage<core::InputError>(::testing::HasSubstr("elbow")));
}

void expect_error(const std::string& yaml, const std::string& where, const std::string& what) {
  EXPECT_THAT([&] { (void)parse_scene(yaml, kSource); },
              ::testing::ThrowsMessage<core::InputError>(
                  ::testing::AllOf(::testing::HasSubstr(kSource.string() + ":" + where), ::testing::HasSubstr(what))));
}

TEST(Scene, ReadsTheSkinsCompliance) {
  const Scene rigid = parse_scene(edited("  force_noise_N", "  stiffness_N_m: 0\n  damping_N_s_m: 50"), kSource);
  EXPECT_EQ(rigid.skin_stiffness_N_m, 0.0);
  EXPECT_EQ(rigid.skin_damping_N_s_m, 50.0);
}

TEST(Scene, ReadsTheTaxelSkin) {
  const Scene plain = parse_scene(edited("  force_noise_N", "  force_noise_N: 0.01"), kSource);
  EXPECT_EQ(plain.sensor.taxel_pitch_m, 0.0);
  const Scene taxels = parse_scene(edited("  force_noise_N", "  taxel_pitch_m: 0.004\n  taxel_faces: all\n"
                                                             "  taxel_compression_m: 0.002\n  taxel_min_move_m: 0"),
                                   kSource);
  EXPECT_EQ(taxels.sensor.taxel_pitch_m, 0.004);
  EXPECT_EQ(taxels.sensor.taxel_faces, sim::TaxelFaces::all);
  EXPECT_EQ(taxels.sensor.taxel_compression_m, 0.002);
  EXPECT_EQ(taxels.sensor.taxel_min_move_m, 0.0);
  expect_error(edited("  force_noise_N", "  taxel_pitch_m: 0.0005"), "16:",
               "key 'sensor.taxel_pitch_m': must be 0 (no taxels) or in [0.001, 0.02], got 0.0005");
  expect_error(edited("  force_noise_N", "  taxel_pitch_m: -1"), "16:", "key 'sensor.taxel_pitch_m': must be 0");
  expect_error(edited("  force_noise_N", "  taxel_faces: back"), "16:",
               "key 'sensor.taxel_faces': expected palm or all, got 'back'");
  expect_error(edited("  force_noise_N", "  taxel_compression_m: 0"), "16:",
               "key 'sensor.taxel_compression_m': must be in [0.0001, 0.01], got 0");
  expect_error(edited("  force_noise_N", "  taxel_min_move_m: 0.5"), "16:",
               "key 'sensor.taxel_min_move_m': must be in [0, 0.1], got 0.5");
}

TEST(Scene, UnknownKeyNamesFileLineAndKey) {
  expect_error(edited("  force_noise_N", "  force_noice_N: 0.01"), "16:", "unknown key 'sensor.force_noice_N'");
  expect_error(edited("seed: 42", "sed: 42"), "24:", "unknown key 'sed'");
  expect_error(edited("  pose: {xyz", "  pose: {xyz: [0.5, 0, 0], rot: [0, 0, 0]}"), "12:", "unknown key 'object.pose.rot'");
}

TEST(Scene, WrongTypeNamesFileLineAndKey) {
  expect_error(edited("duration_s", "duration_s: long"), "23:", "key 'duration_s': expected a number, got 'long'");
  expect_error(edited("  pose: {xyz", "  pose: {xyz: [0.5, 0]}"), "12:", "key 'object.pose.xyz': expected a list of 3 numbers");
  expect_error(edited("  name: active", "  name: [active]"), "18:", "key 'controller.name': expected a string");
  expect_error(edited("seed: 42", "seed: -3"), "24:", "key 'seed': expected a non-negative integer");
  expect_error(edited("  force_noise_N", "  force_noise_N: -0.01"), "16:", "key 'sensor.force_noise_N': must be >= 0, got -");
  expect_error(edited("  force_noise_N", "  stiffness_N_m: -1"), "16:", "key 'sensor.stiffness_N_m': must be >= 0, got -");
  expect_error(edited("duration_s", "duration_s: 0"), "23:", "key 'duration_s': must be in (0, 1800], got 0");
  expect_error(edited("  - {rpy", "  - {rpy: [0, 0, 0], until_touching: index_link_0}"), "22:",
               "key 'references[1].until_touching': expected a list of link names");
  expect_error(edited("  - {rpy", "  - {rpy: [0, 0, 0], until: [index_link_0]}"), "22:",
               "unknown key 'references[1].until'");
}

/// kScene with an exploration block (lines 23–26) instead of duration_s, and
/// no references when `references` is false.
std::string exploring(const std::string& strategy_line, const std::string& region_line, const std::string& budget_line,
                      bool references = true) {
  std::string text = edited("duration_s", "exploration:\n" + strategy_line + "\n" + region_line + "\n" + budget_line);
  if (!references) {
    const auto at = text.find("references:");
    text.erase(at, text.find("exploration:") - at);
  }
  return text;
}

TEST(Scene, ReadsTheExplorationBlockWhoseBudgetIsTheDuration) {
  const Scene scene = parse_scene(exploring("  strategy: random", "  region: {center: [0, 0, 0.06], size: [0.3, 0.2, 0.15]}",
                                            "  budget_s: 120", false),
                                  kSource);
  ASSERT_TRUE(scene.exploration);
  EXPECT_EQ(scene.exploration->strategy, "random");
  ASSERT_TRUE(scene.exploration->region);
  EXPECT_EQ(scene.exploration->region->center_m, Eigen::Vector3d(0, 0, 0.06));
  EXPECT_EQ(scene.exploration->region->size_m, Eigen::Vector3d(0.3, 0.2, 0.15));
  EXPECT_EQ(scene.duration_s, 120.0);
  EXPECT_TRUE(scene.references.empty());

  // fixed needs no region and runs the references for duration_s; the
  // budget stays for a planner that may replace them.
  const Scene fixed = parse_scene(exploring("  strategy: fixed", "", "  budget_s: 5") + "duration_s: 7\n", kSource);
  EXPECT_FALSE(fixed.exploration->region);
  EXPECT_EQ(fixed.references.size(), 2u);
  EXPECT_EQ(fixed.duration_s, 7.0);
  EXPECT_EQ(fixed.exploration->budget_s, 5.0);
  EXPECT_EQ(fixed.exploration->references_duration_s, 7.0);
  EXPECT_FALSE(parse_scene(kScene, kSource).exploration);

  // A planner's run lasts its budget; the references' duration is kept.
  const Scene planned = parse_scene(
      exploring("  strategy: next-best-touch", "  region: {center: [0, 0, 0.06], size: [0.3, 0.2, 0.15]}",
                "  budget_s: 90") +
          "duration_s: 7\n",
      kSource);
  EXPECT_EQ(planned.exploration->strategy, "next-best-touch");
  EXPECT_EQ(planned.duration_s, 90.0);
  EXPECT_EQ(planned.exploration->references_duration_s, 7.0);
}

TEST(Scene, BadExplorationNamesFileLineAndKey) {
  const std::string region = "  region: {center: [0, 0, 0.06], size: [0.3, 0.3, 0.15]}";
  expect_error(exploring("  strategy: spiral", region, "  budget_s: 10"), "24:",
               "key 'exploration.strategy': unknown strategy 'spiral' (strategies: fixed, random, next-best-touch)");
  expect_error(exploring("  strategy: random", "  region: {center: [0, 0, 0.06], size: [0.3, 0, 0.15]}", "  budget_s: 10"),
               "25:", "key 'exploration.region.size': every edge must be > 0 m, got [0.3, 0, 0.15]");
  expect_error(exploring("  strategy: random", "  region: {center: [0, 0], size: [0.3, 0.3, 0.15]}", "  budget_s: 10"),
               "25:", "key 'exploration.region.center': expected a list of 3 numbers");
  expect_error(exploring("  strategy: random", "  region: {size: [0.3, 0.3, 0.15]}", "  budget_s: 10"), "25:",
               "missing key 'exploration.region.center'");
  expect_error(exploring("  strategy: random", "", "  budget_s: 10"), "24:", "missing key 'exploration.region'");
  expect_error(exploring("  strategy: random", region, "  budget_s: 0"), "26:",
               "key 'exploration.budget_s': must be in (0, 1800] s, got 0");
  expect_error(exploring("  strategy: random", region, "  budget_s: 1801"), "26:",
               "key 'exploration.budget_s': must be in (0, 1800] s, got 1801");
  expect_error(exploring("  strategy: random", region, "  budget: 10"), "26:", "unknown key 'exploration.budget'");
  expect_error(exploring("  strategy: random", region, ""), "24:", "missing key 'exploration.budget_s'");
  expect_error(exploring("  strategy: fixed", "", "  budget_s: 10"), "24:", "missing key 'duration_s' (strategy 'fixed'");
  expect_error(exploring("  strategy: random", region, "  budget_s: 10") + "duration_s: 0\n", "28:",
               "key 'duration_s': must be in (0, 1800], got 0");
}

TEST(Scene, ReadsTheTouchAndNamesItsBadKeys) {
  const std::string region = "  region: {center: [0, 0, 0.06], size: [0.3, 0.3, 0.15]}";
  const auto with_touch = [&](const std::string& touch) {
    return exploring("  strategy: next-best-touch", region, "  budget_s: 10\n  touch: " + touch);
  };
  const Scene scene = parse_scene(with_touch("{press_m: 0.05, stroke_m: 0, candidates: 12, max_tilt_rad: 0.3}"), kSource);
  const TouchOptions& touch = scene.exploration->touch;
  EXPECT_EQ(touch.press_m, 0.05);
  EXPECT_EQ(touch.stroke_m, 0.0);
  EXPECT_EQ(touch.candidates, 12);
  EXPECT_EQ(touch.max_tilt_rad, 0.3);
  EXPECT_EQ(touch.clearance_m, TouchOptions{}.clearance_m);  // unwritten keys keep the defaults
  EXPECT_EQ(parse_scene(exploring("  strategy: random", region, "  budget_s: 10"), kSource).exploration->touch.press_m,
            TouchOptions{}.press_m);

  expect_error(with_touch("{press: 0.05}"), "27:", "unknown key 'exploration.touch.press'");
  expect_error(with_touch("{press_m: -0.01}"), "27:", "exploration.touch.press_m");
  expect_error(with_touch("{max_tilt_rad: 2}"), "27:", "exploration.touch.max_tilt_rad");
  expect_error(with_touch("{candidates: 2.5}"), "27:", "key 'exploration.touch.candidates': expected a non-negative integer");
  expect_error(with_touch("{candidates: 60}"), "27:", "exploration.touch.candidates");  // more than max_draws
  expect_error(with_touch("{stroke_speed_fraction: 0}"), "27:", "exploration.touch.stroke_speed_fraction");
  expect_error(with_touch("[1, 2]"), "27:", "key 'exploration.touch': expected a map");
}

TEST(Scene, ReadsThePlungePostureAndRefusesOneNotAmongTheHandPostures) {
  const std::string region = "  region: {center: [0, 0, 0.06], size: [0.3, 0.3, 0.15]}";
  const auto plunging = [&](const std::string& name, const std::string& touch) {
    std::string text =
        exploring("  strategy: next-best-touch", region, "  budget_s: 10\n  plunge_posture: " + name + "\n  touch: " + touch);
    const auto at = text.find("object:");
    return text.insert(at, "hand_postures:\n  closed_row: {index_joint_0: -0.45}\n");
  };
  const Scene scene = parse_scene(
      plunging("closed_row",
               "{plunge_fraction: 0.5, plunge_open_s: 2, plunge_turn_rad: 1.2, plunge_turn_speed_fraction: 0.3, side_fraction: 0.2}"),
      kSource);
  EXPECT_EQ(scene.exploration->plunge_posture, "closed_row");
  EXPECT_EQ(scene.exploration->touch.plunge_fraction, 0.5);
  EXPECT_EQ(scene.exploration->touch.plunge_open_s, 2.0);
  EXPECT_EQ(scene.exploration->touch.plunge_turn_rad, 1.2);
  EXPECT_EQ(scene.exploration->touch.plunge_turn_speed_fraction, 0.3);
  EXPECT_EQ(scene.exploration->touch.side_fraction, 0.2);
  EXPECT_TRUE(parse_scene(exploring("  strategy: random", region, "  budget_s: 10"), kSource).exploration->plunge_posture.empty());

  expect_error(plunging("open_row", "{}"), "29:", "key 'exploration.plunge_posture': no posture 'open_row' in hand_postures");
  expect_error(plunging("closed_row", "{plunge_fraction: 1.5}"), "30:", "exploration.touch.plunge_fraction");
  expect_error(plunging("closed_row", "{plunge_open_s: -1}"), "30:", "exploration.touch.plunge_open_s");
  expect_error(plunging("closed_row", "{plunge_turn_rad: 4}"), "30:", "exploration.touch.plunge_turn_rad");
  expect_error(plunging("closed_row", "{plunge_turn_speed_fraction: 0}"), "30:",
               "exploration.touch.plunge_turn_speed_fraction");
  expect_error(plunging("closed_row", "{side_fraction: -0.1}"), "30:", "exploration.touch.side_fraction");
}

TEST(Scene, ReadsHandPosturesAndChecksTheReferencesThatNameThem) {
  const std::string with_posture =
      edited("object:", "hand_postures:\n  closed: {index_joint_0: -0.4}\nobject:");
  const std::string text = [&] {
    std::string t = with_posture;
    const auto at = t.find("  - {rpy");
    t.replace(at, t.find('\n', at) - at, "  - {rpy: [0, 0, 0], hand_posture: closed, wait_s: 2.5}");
    return t;
  }();
  const Scene scene = parse_scene(text, "scene.yaml");
  ASSERT_EQ(scene.references.size(), 2u);
  EXPECT_EQ(scene.references[1].hand_posture, "closed");
  EXPECT_DOUBLE_EQ(scene.references[1].wait_s, 2.5);
  EXPECT_DOUBLE_EQ(scene.hand_postures_rad.at("closed").at("index_joint_0"), -0.4);

  auto replaced = [&](const std::string& reference) {
    std::string t = with_posture;
    const auto at = t.find("  - {rpy");
    t.replace(at, t.find('\n', at) - at, reference);
    return t;
  };
  expect_error(replaced("  - {rpy: [0, 0, 0], hand_posture: open}"), "24:", "key 'references[1].hand_posture': no posture 'open' in hand_postures");
  expect_error(replaced("  - {rpy: [0, 0, 0], wait_s: -1}"), "24:", "key 'references[1].wait_s': must be in [0, 1800] s, got -1");
  expect_error(edited("object:", "hand_postures:\n  closed: [0.1]\nobject:"), "11:", "key 'hand_postures.closed': expected a map of joint name to angle");
}

TEST(Scene, MissingKeyNamesFileLineAndKey) {
  expect_error(edited("duration_s", ""), "1:", "missing key 'duration_s'");
  expect_error(edited("  mesh: objects", ""), "11:", "missing key 'object.mesh'");  // the map's first line
  expect_error(edited("  mount_link: lwr_link_7", ""), "3:", "missing key 'robot.mount_link'");
}

TEST(Scene, ReadsAndChecksThePlacementNoise) {
  const Scene plain = parse_scene(kScene, kSource);
  EXPECT_EQ(plain.object_placement_noise.xy_m, 0.0);
  EXPECT_EQ(plain.object_placement_noise.yaw_rad, 0.0);
  const Scene noisy =
      parse_scene(edited("  pose: {xyz", "  pose: {xyz: [0.5, 0, 0]}\n  placement_noise: {xy_m: 0.005, yaw_rad: 0.03}"),
                  kSource);
  EXPECT_EQ(noisy.object_placement_noise.xy_m, 0.005);
  EXPECT_EQ(noisy.object_placement_noise.yaw_rad, 0.03);
  expect_error(edited("  pose: {xyz", "  pose: {xyz: [0.5, 0, 0]}\n  placement_noise: {xy_m: -0.005}"), "13:",
               "key 'object.placement_noise.xy_m': must be >= 0, got -");
  expect_error(edited("  pose: {xyz", "  pose: {xyz: [0.5, 0, 0]}\n  placement_noise: {z_m: 0.005}"), "13:",
               "unknown key 'object.placement_noise.z_m'");
}

TEST(Scene, MalformedYamlNamesTheLine) {
  expect_error(edited("  force_noise_N", "  force_noise_N: [0.01"), "", "test-scene.yaml:");
  EXPECT_THROW((void)load_scene(kSource.parent_path() / "no-such-scene.yaml"), core::InputError);
}

}  // namespace
}  // namespace palpate::experiment
