#include "palpate/core/cloud_io.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <random>

#include "palpate/core/input_error.hpp"
#include "../support/scratch_dir.hpp"

namespace palpate::core {
namespace {

using palpate::testing::fresh_dir;

TactileCloud random_cloud(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(-0.2, 0.2);
  TactileCloud cloud;
  for (std::size_t i = 0; i < n; ++i) {
    TactileSample s;
    s.position = Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng));
    s.normal = Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng)).normalized();
    s.force_N = 0.5 + uniform(rng);
    s.t_s = 1e-3 * static_cast<double>(i);
    s.link = static_cast<std::int32_t>(i % 16);
    // Every third sample from a link's merged contact (taxel −1).
    s.taxel = i % 3 == 0 ? -1 : static_cast<std::int32_t>(i % 700);
    cloud.samples.push_back(s);
  }
  return cloud;
}

void expect_same_samples(const TactileCloud& a, const TactileCloud& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    // Written as float32: relative precision 6e-8.
    EXPECT_TRUE(a.samples[i].position.isApprox(b.samples[i].position, 1e-6)) << i;
    EXPECT_TRUE(a.samples[i].normal.isApprox(b.samples[i].normal, 1e-6)) << i;
    EXPECT_NEAR(a.samples[i].force_N, b.samples[i].force_N, 1e-6) << i;
    EXPECT_NEAR(a.samples[i].t_s, b.samples[i].t_s, 1e-6) << i;
    EXPECT_EQ(a.samples[i].link, b.samples[i].link) << i;
    EXPECT_EQ(a.samples[i].taxel, b.samples[i].taxel) << i;
  }
}

class CloudRoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(CloudRoundTrip, KeepsEveryField) {
  const auto dir = fresh_dir("cloud_rt");
  const TactileCloud cloud = random_cloud(1000, 7);
  write_cloud(cloud, dir / ("c" + GetParam()));
  const TactileCloud loaded = read_cloud(dir / ("c" + GetParam()));
  EXPECT_TRUE(loaded.has_normals && loaded.has_force && loaded.has_time && loaded.has_link && loaded.has_taxel);
  expect_same_samples(cloud, loaded);
}

TEST_P(CloudRoundTrip, EmptyCloud) {
  const auto dir = fresh_dir("cloud_empty");
  write_cloud(TactileCloud{}, dir / ("c" + GetParam()));
  EXPECT_TRUE(read_cloud(dir / ("c" + GetParam())).empty());
}

INSTANTIATE_TEST_SUITE_P(Formats, CloudRoundTrip, ::testing::Values(".pcd", ".ply"));

TEST(CloudIo, WrittenFilesAreByteIdenticalForTheSameCloud) {
  const auto dir = fresh_dir("cloud_bytes");
  const TactileCloud cloud = random_cloud(200, 3);
  for (const std::string ext : {".pcd", ".ply"}) {
    write_cloud(cloud, dir / ("a" + ext));
    write_cloud(cloud, dir / ("b" + ext));
    std::ifstream a(dir / ("a" + ext), std::ios::binary), b(dir / ("b" + ext), std::ios::binary);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(a), {}), std::string(std::istreambuf_iterator<char>(b), {}));
  }
}

TEST(CloudIo, PlyHeaderUsesTheNamesMeshLabAndCloudCompareRead) {
  const auto dir = fresh_dir("cloud_ply_header");
  write_cloud(random_cloud(2, 5), dir / "c.ply");
  std::ifstream in(dir / "c.ply", std::ios::binary);
  std::string header, line;
  while (std::getline(in, line) && line != "end_header") header += line + "\n";
  EXPECT_NE(header.find("format binary_little_endian 1.0\n"), std::string::npos);
  EXPECT_NE(header.find("element vertex 2\n"), std::string::npos);
  EXPECT_NE(header.find("property float x\nproperty float y\nproperty float z\n"
                        "property float nx\nproperty float ny\nproperty float nz\n"
                        "property float force\nproperty float t\nproperty int link\nproperty int taxel\n"),
            std::string::npos)
      << header;
}

TEST(CloudIo, AsciiPcdWithOnlyXyzGetsDefaults) {
  const auto dir = fresh_dir("cloud_ascii_pcd");
  std::ofstream(dir / "xyz.pcd") << "# from another tool\nVERSION .7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\n"
                                    "COUNT 1 1 1 1\nWIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n"
                                    "0.1 0.2 0.3 4.2e6\n-1 -2 -3 0\n";
  const TactileCloud cloud = read_cloud(dir / "xyz.pcd");
  ASSERT_EQ(cloud.size(), 2u);
  EXPECT_FALSE(cloud.has_normals);
  EXPECT_FALSE(cloud.has_time);
  EXPECT_FALSE(cloud.has_taxel);
  EXPECT_TRUE(cloud.samples[1].position.isApprox(Eigen::Vector3d(-1, -2, -3)));
  EXPECT_EQ(cloud.samples[1].normal, Eigen::Vector3d::Zero());
  EXPECT_EQ(cloud.samples[1].link, -1);
  EXPECT_EQ(cloud.samples[1].taxel, -1);
}

TEST(CloudIo, CloudsWrittenBeforeTheTaxelFieldReadWithoutIt) {
  // palpate's record before taxels: x y z normal_x normal_y normal_z force t link.
  const auto dir = fresh_dir("cloud_no_taxel");
  std::ofstream(dir / "old.pcd") << "VERSION 0.7\nFIELDS x y z normal_x normal_y normal_z force t link\n"
                                    "SIZE 4 4 4 4 4 4 4 4 4\nTYPE F F F F F F F F I\nCOUNT 1 1 1 1 1 1 1 1 1\n"
                                    "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n0.1 0.2 0.3 0 0 1 0.5 0.25 7\n";
  std::ofstream(dir / "old.ply") << "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                    "property float z\nproperty int link\nend_header\n0.1 0.2 0.3 7\n";
  for (const char* name : {"old.pcd", "old.ply"}) {
    const TactileCloud cloud = read_cloud(dir / name);
    ASSERT_EQ(cloud.size(), 1u) << name;
    EXPECT_TRUE(cloud.has_link) << name;
    EXPECT_FALSE(cloud.has_taxel) << name;
    EXPECT_EQ(cloud.samples[0].link, 7) << name;
    EXPECT_EQ(cloud.samples[0].taxel, -1) << name;
  }
}

TEST(CloudIo, ATaxelThatIsNotAWholeNumberIsRefused) {
  const auto dir = fresh_dir("cloud_bad_taxel");
  std::ofstream(dir / "bad.ply") << "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                    "property float z\nproperty float taxel\nend_header\n0.1 0.2 0.3 2.5\n";
  try {
    static_cast<void>(read_cloud(dir / "bad.ply"));
    ADD_FAILURE() << "read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("taxel 2.5 is not a whole number"), std::string::npos) << e.what();
  }
}

TEST(CloudIo, BinaryPcdWithDoublesAndArrayField) {
  const auto dir = fresh_dir("cloud_double_pcd");
  {
    std::ofstream out(dir / "d.pcd", std::ios::binary);
    out << "VERSION 0.7\nFIELDS x y z hist normal_x normal_y normal_z\nSIZE 8 8 8 4 4 4 4\nTYPE F F F U F F F\n"
           "COUNT 1 1 1 3 1 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA binary\n";
    const double xyz[3] = {0.25, -0.5, 1.0};
    const std::uint32_t hist[3] = {1, 2, 3};
    const float normal[3] = {0, 1, 0};
    out.write(reinterpret_cast<const char*>(xyz), sizeof xyz);
    out.write(reinterpret_cast<const char*>(hist), sizeof hist);
    out.write(reinterpret_cast<const char*>(normal), sizeof normal);
  }
  const TactileCloud cloud = read_cloud(dir / "d.pcd");
  ASSERT_EQ(cloud.size(), 1u);
  EXPECT_EQ(cloud.samples[0].position, Eigen::Vector3d(0.25, -0.5, 1.0));
  EXPECT_EQ(cloud.samples[0].normal, Eigen::Vector3d(0, 1, 0));
  EXPECT_TRUE(cloud.has_normals);
}

TEST(CloudIo, BinaryCompressedPcd) {
  // Two points, fields x y z (float). Uncompressed, field by field:
  // x: 1.0 1.0, y: 1.0 1.0, z: 2.0 2.0 (24 bytes). LZF stream: a literal run
  // of the first 4 bytes, a back reference copying the next 20 bytes would
  // need them repeated; use a literal of the first 16 bytes (x, y) then a
  // literal of z.
  const float values[6] = {1, 1, 1, 1, 2, 2};
  unsigned char raw[24];
  std::memcpy(raw, values, sizeof raw);
  std::vector<unsigned char> lzf;
  lzf.push_back(3);  // literal of 4 bytes: first 1.0f
  lzf.insert(lzf.end(), raw, raw + 4);
  // back reference: 12 bytes (three more 1.0f) from 4 bytes back:
  // control = ((12 - 2) = 10 → 7 | extra 3) << 5 | (offset - 1) >> 8
  lzf.push_back(static_cast<unsigned char>(7 << 5));
  lzf.push_back(10 - 7);
  lzf.push_back(3);  // offset - 1 low byte
  lzf.push_back(7);  // literal of 8 bytes: z values
  lzf.insert(lzf.end(), raw + 16, raw + 24);

  const auto dir = fresh_dir("cloud_lzf");
  {
    std::ofstream out(dir / "c.pcd", std::ios::binary);
    out << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\n"
           "DATA binary_compressed\n";
    const std::uint32_t sizes[2] = {static_cast<std::uint32_t>(lzf.size()), 24};
    out.write(reinterpret_cast<const char*>(sizes), sizeof sizes);
    out.write(reinterpret_cast<const char*>(lzf.data()), static_cast<std::streamsize>(lzf.size()));
  }
  const TactileCloud cloud = read_cloud(dir / "c.pcd");
  ASSERT_EQ(cloud.size(), 2u);
  EXPECT_EQ(cloud.samples[0].position, Eigen::Vector3d(1, 1, 2));
  EXPECT_EQ(cloud.samples[1].position, Eigen::Vector3d(1, 1, 2));
}

TEST(CloudIo, AsciiPlyWithNxAndDoubleAndFaces) {
  const auto dir = fresh_dir("cloud_ascii_ply");
  std::ofstream(dir / "m.ply") << "ply\r\nformat ascii 1.0\r\ncomment MeshLab\r\nelement vertex 3\r\n"
                                  "property double x\r\nproperty double y\r\nproperty double z\r\n"
                                  "property float nx\r\nproperty float ny\r\nproperty float nz\r\n"
                                  "property uchar red\r\nelement face 1\r\nproperty list uchar int vertex_indices\r\n"
                                  "end_header\r\n0 0 0 0 0 1 255\r\n1 0 0 0 0 1 0\r\n0 1 0 0 0 1 9\r\n3 0 1 2\r\n";
  const TactileCloud cloud = read_cloud(dir / "m.ply");
  ASSERT_EQ(cloud.size(), 3u);
  EXPECT_TRUE(cloud.has_normals);
  EXPECT_FALSE(cloud.has_force);
  EXPECT_EQ(cloud.samples[1].position, Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(cloud.samples[2].normal, Eigen::Vector3d(0, 0, 1));
}

TEST(CloudIo, BigEndianPly) {
  const auto dir = fresh_dir("cloud_be_ply");
  {
    std::ofstream out(dir / "be.ply", std::ios::binary);
    out << "ply\nformat binary_big_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
           "property float z\nproperty int link\nend_header\n";
    const float xyz[3] = {0.5f, -0.25f, 2.0f};
    for (float v : xyz) {
      unsigned char bytes[4];
      std::memcpy(bytes, &v, 4);
      std::reverse(bytes, bytes + 4);
      out.write(reinterpret_cast<const char*>(bytes), 4);
    }
    const unsigned char link[4] = {0, 0, 0, 5};
    out.write(reinterpret_cast<const char*>(link), 4);
  }
  const TactileCloud cloud = read_cloud(dir / "be.ply");
  ASSERT_EQ(cloud.size(), 1u);
  EXPECT_EQ(cloud.samples[0].position, Eigen::Vector3d(0.5, -0.25, 2.0));
  EXPECT_EQ(cloud.samples[0].link, 5);
}

TEST(CloudIo, BadInputNamesFileAndProblem) {
  const auto dir = fresh_dir("cloud_bad");
  const auto expect_error = [](const std::filesystem::path& path, const std::string& fragment) {
    try {
      (void)read_cloud(path);
      ADD_FAILURE() << "no error for " << path;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path.string()), std::string::npos) << what;
      EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
  };
  expect_error(dir / "missing.pcd", "no such file");
  std::ofstream(dir / "c.xyz") << "0 0 0\n";
  expect_error(dir / "c.xyz", "unsupported cloud extension");
  std::ofstream(dir / "nan.pcd") << "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n"
                                    "0 0 0\nnan 0 0\n";
  expect_error(dir / "nan.pcd", "sample 1 has a non-finite position");
  std::ofstream(dir / "short.pcd") << "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA ascii\n0 0 0\n         \n";
  expect_error(dir / "short.pcd", "ends after 1 of 3 points");
  std::ofstream(dir / "noxyz.pcd") << "FIELDS a b\nSIZE 4 4\nTYPE F F\nWIDTH 0\nHEIGHT 1\nPOINTS 0\nDATA ascii\n";
  expect_error(dir / "noxyz.pcd", "no x y z");
  std::ofstream(dir / "word.pcd") << "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n0 zero 0\n";
  expect_error(dir / "word.pcd", "not a number");
  std::ofstream(dir / "header.ply") << "ply\nformat ascii 1.0\nelement vertex 1\nproperty quaternion x\nend_header\n";
  expect_error(dir / "header.ply", ":4: unknown PLY property type");
  std::ofstream(dir / "cut.ply") << "ply\nformat binary_little_endian 1.0\nelement vertex 10\nproperty float x\n"
                                    "property float y\nproperty float z\nend_header\n1234";
  expect_error(dir / "cut.ply", "declares 10 'vertex' elements, more than the 4 bytes after it can hold");
  // Bytes enough for the count, but 4 of the 6 values.
  std::ofstream(dir / "short.ply") << "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
                                      "property float y\nproperty float z\nend_header\n0 0 0 0     \n";
  expect_error(dir / "short.ply", "PLY body ends");
  std::ofstream(dir / "huge.ply") << "ply\nformat ascii 1.0\nelement vertex 1099511627776\nproperty float x\n"
                                     "property float y\nproperty float z\nend_header\n0 0 0\n";
  expect_error(dir / "huge.ply", "declares 1099511627776 'vertex' elements");
  std::ofstream(dir / "notply.ply") << "solid stl\n";
  expect_error(dir / "notply.ply", "not a PLY file");
  const std::string xyz = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n";
  std::ofstream(dir / "wide.pcd") << xyz << "WIDTH 4294967295\nHEIGHT 1\nPOINTS 4294967295\nDATA ascii\n0 0 0\n";
  expect_error(dir / "wide.pcd", "declares 4294967295 points, more than the 6 bytes after it can hold");
  std::ofstream(dir / "wide_binary.pcd") << xyz << "WIDTH 1000\nHEIGHT 1\nPOINTS 1000\nDATA binary\n123456789012";
  expect_error(dir / "wide_binary.pcd", "declares 1000 points");
  std::ofstream(dir / "points.pcd") << xyz << "WIDTH 2\nHEIGHT 2\nPOINTS 3\nDATA ascii\n0 0 0\n0 0 0\n0 0 0\n";
  expect_error(dir / "points.pcd", "PCD POINTS 3 differs from WIDTH × HEIGHT = 2 × 2");
  std::ofstream(dir / "letters.pcd") << xyz << "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n0 0.01x 0\n";
  expect_error(dir / "letters.pcd", "point 0: '0.01x' is not a number");
  std::ofstream(dir / "count.pcd") << xyz << "COUNT 1 0 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n0 0\n";
  expect_error(dir / "count.pcd", "PCD field y: COUNT 0 is not in [1, 1000000]");
  std::ofstream(dir / "width.pcd") << xyz << "WIDTH 1x\nHEIGHT 1\nPOINTS 1\nDATA ascii\n0 0 0\n";
  expect_error(dir / "width.pcd", ":4: PCD WIDTH '1x' is not a non-negative integer");
  // Found by the fuzz targets: sizes that wrapped round when cast to int.
  std::ofstream(dir / "size.pcd") << "FIELDS x y z\nSIZE 4 4 4294967300\nTYPE F F F\nWIDTH 1\nHEIGHT 1\nPOINTS 1\n"
                                     "DATA binary\n123456789012";
  expect_error(dir / "size.pcd", "PCD field z: SIZE 4294967300 is not 1, 2, 4 or 8");
  std::ofstream(dir / "count_huge.pcd") << xyz << "COUNT 1 1 4294967295\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA binary\n1234";
  expect_error(dir / "count_huge.pcd", "COUNT 4294967295 is not in [1, 1000000]");
  // Found by the fuzz targets: a link beyond int (its cast was undefined).
  std::ofstream(dir / "link.pcd") << "FIELDS x y z link\nSIZE 4 4 4 4\nTYPE F F F F\nWIDTH 1\nHEIGHT 1\nPOINTS 1\n"
                                     "DATA ascii\n0 0 0 2.18e20\n";
  expect_error(dir / "link.pcd", "point 0: link 2.18e+20 is not a whole number in int's range");
  std::ofstream(dir / "link.ply") << "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                     "property float z\nproperty float link\nend_header\n0 0 0 1.5\n";
  expect_error(dir / "link.ply", "point 0: link 1.5 is not a whole number");
  expect_error(dir, "is a directory, not a cloud file");
}

TEST(CloudIo, WriteToMissingDirectoryIsInputError) {
  const auto dir = fresh_dir("cloud_write_bad");
  EXPECT_THROW(write_cloud(random_cloud(3, 1), dir / "nope" / "c.pcd"), InputError);
  EXPECT_THROW(write_cloud(random_cloud(3, 1), dir / "c.xyz"), InputError);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

}  // namespace
}  // namespace palpate::core
