// The occupancy recorder on a box swept through known space, and the .bt it writes.

#include "palpate/reconstruct/occupancy.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <vector>

#include "../support/scratch_dir.hpp"
#include "palpate/core/input_error.hpp"

namespace palpate::reconstruct {
namespace {

namespace fs = std::filesystem;

constexpr double kResolution = 0.002;
constexpr double kVoxel_m3 = kResolution * kResolution * kResolution;
constexpr double kVolumeTolerance_m3 = 1e-12;

/// A 20 mm cube on link 1 (link 0 is a bystander that never moves), swept
/// along +x from x = 0 to 0.1 m in 1000 steps of 0.1 mm.
struct Sweep {
  static constexpr int kSteps = 1000;
  static constexpr double kLength_m = 0.1;

  static geometry::LinkPrimitive cube() {
    geometry::LinkPrimitive volume;
    volume.link = 1;
    volume.shape = geometry::Box{Eigen::Vector3d::Constant(0.02)};
    return volume;
  }

  /// Runs the sweep; `contacts_at(step)` gives the contacts sensed at that step.
  template <typename ContactsAt>
  static void run(OccupancyRecorder& recorder, ContactsAt contacts_at) {
    std::vector<Eigen::Isometry3d> T_world_link(2, Eigen::Isometry3d::Identity());
    for (int step = 0; step <= kSteps; ++step) {
      T_world_link[1].translation() = Eigen::Vector3d(kLength_m * step / kSteps, 0.0, 0.0);
      const std::vector<core::Contact> contacts = contacts_at(step);
      core::StepRecord record;
      record.t_s = 0.001 * step;
      record.contacts = contacts;
      record.T_world_link = T_world_link;
      recorder.record(record);
    }
  }
};

core::Contact contact_at(const Eigen::Vector3d& p_world) {
  core::Contact contact;
  contact.position = p_world;
  contact.force_N = 1.0;
  contact.link = 1;
  return contact;
}

// Voxels are [k·res, (k+1)·res) cells, so these boxes hold whole voxels.
const Eigen::AlignedBox3d kSwept(Eigen::Vector3d(0.0, -0.01, -0.01), Eigen::Vector3d(0.1, 0.01, 0.01));
const Eigen::AlignedBox3d kBeside(Eigen::Vector3d(0.0, 0.02, -0.01), Eigen::Vector3d(0.1, 0.04, 0.01));

class OccupancySweep : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::fresh_dir("occupancy_sweep"); }
  void TearDown() override { fs::remove_all(dir_); }

  /// Touched before the cube arrives (0.05, 0, 0), after it has passed
  /// (0.02, 0, 0) and beside its path (0.05, 0.03, 0): three voxels.
  void sweep(OccupancyRecorder& recorder) const {
    Sweep::run(recorder, [](int step) {
      std::vector<core::Contact> contacts;
      if (step < 10) contacts.push_back(contact_at({0.0501, 0.0001, 0.0001}));
      if (step > 900) contacts.push_back(contact_at({0.0201, 0.0001, 0.0001}));
      if (step == 500) contacts.push_back(contact_at({0.0501, 0.0301, 0.0001}));
      return contacts;
    });
  }

  fs::path dir_;
};

TEST_F(OccupancySweep, SweptVoxelsAreFreeAndTouchedOnesOccupied) {
  OccupancyRecorder recorder({Sweep::cube()}, dir_ / "occupancy.bt");
  sweep(recorder);

  const OccupancyVolumes swept = recorder.measure(kSwept);
  EXPECT_NEAR(swept.occupied_m3, 2 * kVoxel_m3, kVolumeTolerance_m3);
  EXPECT_NEAR(swept.free_m3, kSwept.volume() - 2 * kVoxel_m3, kVolumeTolerance_m3);
  EXPECT_NEAR(swept.unknown_m3, 0.0, kVolumeTolerance_m3);

  const OccupancyVolumes beside = recorder.measure(kBeside);
  EXPECT_NEAR(beside.occupied_m3, kVoxel_m3, kVolumeTolerance_m3);
  EXPECT_NEAR(beside.free_m3, 0.0, kVolumeTolerance_m3);
  EXPECT_NEAR(beside.unknown_m3, kBeside.volume() - kVoxel_m3, kVolumeTolerance_m3);

  // The cube's world extent over the run, x ∈ [-0.01, 0.11]: beyond it nothing.
  const Eigen::AlignedBox3d ahead(Eigen::Vector3d(0.11, -0.01, -0.01), Eigen::Vector3d(0.2, 0.01, 0.01));
  EXPECT_NEAR(recorder.measure(ahead).free_m3, 0.0, kVolumeTolerance_m3);
}

TEST_F(OccupancySweep, MarksOnlyAfterHalfAVoxelOfMotion) {
  OccupancyRecorder recorder({Sweep::cube()}, dir_ / "occupancy.bt");
  sweep(recorder);
  // 0.1 m in steps of 0.1 mm, re-marked every 1 mm: about 100 of 1001 steps.
  EXPECT_GE(recorder.markings(), 90);
  EXPECT_LE(recorder.markings(), 102);
}

TEST_F(OccupancySweep, FinishWritesAMapThatReadsBackTheSame) {
  const fs::path out = dir_ / "occupancy.bt";
  OccupancyRecorder recorder({Sweep::cube()}, out);
  sweep(recorder);
  EXPECT_FALSE(fs::exists(out));
  recorder.finish();
  ASSERT_TRUE(fs::exists(out));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1) << "temporary file left";

  for (const Eigen::AlignedBox3d& box : {kSwept, kBeside}) {
    const OccupancyVolumes before = recorder.measure(box);
    const OccupancyVolumes read = measure_occupancy(dir_, box);  // the run directory
    EXPECT_DOUBLE_EQ(read.resolution_m, kResolution);
    EXPECT_NEAR(read.occupied_m3, before.occupied_m3, kVolumeTolerance_m3);
    EXPECT_NEAR(read.free_m3, before.free_m3, kVolumeTolerance_m3);
  }
  // Without a box: the bounds of the three touched voxels.
  const OccupancyVolumes around = measure_occupancy(out, std::nullopt);
  EXPECT_TRUE(around.box.min().isApprox(Eigen::Vector3d(0.02, 0.0, 0.0), 1e-9));
  EXPECT_TRUE(around.box.max().isApprox(Eigen::Vector3d(0.052, 0.032, 0.002), 1e-9));
  EXPECT_NEAR(around.occupied_m3, 3 * kVoxel_m3, kVolumeTolerance_m3);
}

TEST(OccupancyRecorder, RotationInPlaceIsMotion) {
  geometry::LinkPrimitive rod;
  rod.link = 0;
  rod.shape = geometry::Cylinder{.radius_m = 0.002, .length_m = 0.1};
  const fs::path dir = testing::fresh_dir("occupancy_rotation");
  OccupancyRecorder recorder({rod}, dir / "occupancy.bt");
  std::vector<Eigen::Isometry3d> T_world_link(1, Eigen::Isometry3d::Identity());
  // A quarter turn about x in 900 steps: the rod's ends (0.05 m out) move 79 mm.
  for (int step = 0; step <= 900; ++step) {
    T_world_link[0].linear() = Eigen::AngleAxisd(0.5 * M_PI * step / 900.0, Eigen::Vector3d::UnitX()).matrix();
    core::StepRecord record;
    record.T_world_link = T_world_link;
    recorder.record(record);
  }
  EXPECT_GE(recorder.markings(), 70);
  // The quarter disc the rod swept in the y–z plane (x ≈ 0) is free; the opposite quarter is not.
  const Eigen::AlignedBox3d swept(Eigen::Vector3d(-0.002, -0.03, 0.01), Eigen::Vector3d(0.0, -0.01, 0.03));
  const Eigen::AlignedBox3d opposite(Eigen::Vector3d(-0.002, 0.01, 0.01), Eigen::Vector3d(0.0, 0.03, 0.03));
  EXPECT_GT(recorder.measure(swept).free_m3, 0.9 * swept.volume());
  EXPECT_NEAR(recorder.measure(opposite).free_m3, 0.0, kVolumeTolerance_m3);
  fs::remove_all(dir);
}

TEST(OccupancyRecorder, ATaxelSkinMarksEverySampleOfThePatch) {
  // One link in contact: its merged contact and a 3 × 1 row of taxel samples
  // 4 mm apart on the surface beside it, each in a voxel of its own.
  OccupancyRecorder recorder({Sweep::cube()}, "");
  std::vector<Eigen::Isometry3d> T_world_link(2, Eigen::Isometry3d::Identity());
  T_world_link[1].translation() = Eigen::Vector3d(0.5, 0.5, 0.5);  // the cube far from the patch
  const std::vector<core::Contact> contacts = {contact_at({0.0001, 0.0001, 0.0001})};
  std::vector<core::TactileSample> samples(3);
  for (int i = 0; i < 3; ++i) {
    samples[i].position = Eigen::Vector3d(0.0041 + 0.004 * i, 0.0001, 0.0001);
    samples[i].link = 1;
    samples[i].taxel = i;
  }
  core::StepRecord record;
  record.contacts = contacts;
  record.T_world_link = T_world_link;
  record.taxel_skin = true;
  record.taxel_samples = samples;
  recorder.record(record);
  for (const core::TactileSample& sample : samples) EXPECT_EQ(recorder.state_at(sample.position), VoxelState::occupied);
  EXPECT_EQ(recorder.state_at(contacts[0].position), VoxelState::occupied);
  EXPECT_EQ(recorder.state_at({0.0021, 0.0001, 0.0001}), VoxelState::unknown);  // between two taxels
  const Eigen::AlignedBox3d around(Eigen::Vector3d(-0.01, -0.01, -0.01), Eigen::Vector3d(0.02, 0.01, 0.01));
  EXPECT_NEAR(recorder.measure(around).occupied_m3, 4 * kVoxel_m3, kVolumeTolerance_m3);
}

TEST(OccupancyRecorder, RejectsBadVolumesAndOptions) {
  geometry::LinkPrimitive flat;
  flat.link = 0;
  flat.shape = geometry::Box{Eigen::Vector3d(0.01, 0.01, 0.0)};
  EXPECT_THROW(OccupancyRecorder({flat}, "occupancy.bt"), std::invalid_argument);
  OccupancyOptions options;
  options.resolution_m = 0.0;
  EXPECT_THROW(OccupancyRecorder({}, "occupancy.bt", options), core::InputError);

  OccupancyRecorder recorder({Sweep::cube()}, "occupancy.bt");
  const std::vector<Eigen::Isometry3d> one_link(1, Eigen::Isometry3d::Identity());
  core::StepRecord record;
  record.T_world_link = one_link;
  EXPECT_THROW(recorder.record(record), std::out_of_range);
}

TEST(MeasureOccupancy, RejectsMissingAndForeignFiles) {
  const fs::path dir = testing::fresh_dir("occupancy_files");
  EXPECT_THROW((void)measure_occupancy(dir / "none.bt", std::nullopt), core::InputError);
  std::ofstream(dir / "occupancy.bt") << "ply\nformat ascii 1.0\n";
  EXPECT_THROW((void)measure_occupancy(dir, std::nullopt), core::InputError);

  // A map without contacts has no box of its own.
  OccupancyRecorder recorder({Sweep::cube()}, dir / "empty.bt");
  Sweep::run(recorder, [](int) { return std::vector<core::Contact>{}; });
  recorder.finish();
  EXPECT_THROW((void)measure_occupancy(dir / "empty.bt", std::nullopt), core::InputError);
  EXPECT_GT(measure_occupancy(dir / "empty.bt", kSwept).free_m3, 0.0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace palpate::reconstruct
