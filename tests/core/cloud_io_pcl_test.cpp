// Cross-checks palpate's cloud files against PCL's own reader and writer:
// what palpate writes, PCL reads field by field; what PCL writes (including
// binary_compressed), palpate reads.

#include <gtest/gtest.h>

#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include "palpate/core/cloud_io.hpp"
#include "../support/scratch_dir.hpp"

namespace palpate::core {
namespace {

using palpate::testing::fresh_dir;

TactileCloud small_cloud() {
  TactileCloud cloud;
  for (int i = 0; i < 50; ++i) {
    TactileSample s;
    s.position = Eigen::Vector3d(0.01 * i, -0.02 * i, 0.5);
    s.normal = Eigen::Vector3d(0, std::sin(0.1 * i), std::cos(0.1 * i));
    s.force_N = 0.5;
    s.t_s = 0.001 * i;
    s.link = i % 4;
    cloud.samples.push_back(s);
  }
  return cloud;
}

TEST(CloudIoPcl, PclReadsWhatPalpateWrites) {
  const auto dir = fresh_dir("pcl_reads");
  const TactileCloud cloud = small_cloud();
  for (const std::string ext : {".pcd", ".ply"}) {
    write_cloud(cloud, dir / ("c" + ext));
    pcl::PointCloud<pcl::PointNormal> loaded;
    pcl::PCLPointCloud2 blob;
    const int status = ext == ".pcd" ? pcl::io::loadPCDFile((dir / ("c" + ext)).string(), blob)
                                     : pcl::io::loadPLYFile((dir / ("c" + ext)).string(), blob);
    ASSERT_EQ(status, 0) << ext;
    std::vector<std::string> names;
    for (const auto& field : blob.fields) names.push_back(field.name);
    EXPECT_EQ(names, (std::vector<std::string>{"x", "y", "z", "normal_x", "normal_y", "normal_z", "force", "t", "link",
                                               "taxel"}))
        << ext;
    pcl::fromPCLPointCloud2(blob, loaded);
    ASSERT_EQ(loaded.size(), cloud.size()) << ext;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      EXPECT_NEAR(loaded[i].x, cloud.samples[i].position.x(), 1e-6);
      EXPECT_NEAR(loaded[i].normal_z, cloud.samples[i].normal.z(), 1e-6);
    }
  }
}

TEST(CloudIoPcl, PalpateReadsWhatPclWrites) {
  const auto dir = fresh_dir("palpate_reads");
  pcl::PointCloud<pcl::PointNormal> cloud;
  for (int i = 0; i < 300; ++i) {
    pcl::PointNormal p;
    p.x = 0.001f * static_cast<float>(i % 17);  // repetitive: LZF back-references
    p.y = 0.25f;
    p.z = -0.001f * static_cast<float>(i);
    p.normal_x = 0;
    p.normal_y = 0;
    p.normal_z = 1;
    p.curvature = 0;
    cloud.push_back(p);
  }
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed((dir / "lzf.pcd").string(), cloud), 0);
  ASSERT_EQ(pcl::io::savePCDFileASCII((dir / "ascii.pcd").string(), cloud), 0);
  ASSERT_EQ(pcl::io::savePCDFileBinary((dir / "binary.pcd").string(), cloud), 0);
  ASSERT_EQ(pcl::io::savePLYFileBinary((dir / "binary.ply").string(), cloud), 0);
  ASSERT_EQ(pcl::io::savePLYFileASCII((dir / "ascii.ply").string(), cloud), 0);
  for (const char* name : {"lzf.pcd", "ascii.pcd", "binary.pcd", "binary.ply", "ascii.ply"}) {
    const TactileCloud loaded = read_cloud(dir / name);
    ASSERT_EQ(loaded.size(), cloud.size()) << name;
    EXPECT_TRUE(loaded.has_normals) << name;
    EXPECT_FALSE(loaded.has_time) << name;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      EXPECT_NEAR(loaded.samples[i].position.x(), cloud[i].x, 1e-6) << name << " " << i;
      EXPECT_NEAR(loaded.samples[i].position.z(), cloud[i].z, 1e-6) << name << " " << i;
      EXPECT_NEAR(loaded.samples[i].normal.z(), 1.0, 1e-6) << name << " " << i;
    }
  }
}

}  // namespace
}  // namespace palpate::core
