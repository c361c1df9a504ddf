#include "palpate/core/mesh_io.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <fstream>

#include "palpate/core/input_error.hpp"
#include "../support/scratch_dir.hpp"

namespace palpate::core {
namespace {

using palpate::testing::fresh_dir;

// A closed tetrahedron with outward (CCW from outside) faces.
TriangleMesh tetrahedron() {
  TriangleMesh mesh;
  mesh.vertices.resize(4, 3);
  mesh.vertices << 0, 0, 0, 0.1, 0, 0, 0, 0.1, 0, 0, 0, 0.1;
  mesh.faces.resize(4, 3);
  mesh.faces << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  return mesh;
}

double signed_volume(const TriangleMesh& mesh) {
  double volume = 0.0;
  for (Eigen::Index f = 0; f < mesh.num_faces(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.faces(f, 0));
    const Eigen::Vector3d b = mesh.vertices.row(mesh.faces(f, 1));
    const Eigen::Vector3d c = mesh.vertices.row(mesh.faces(f, 2));
    volume += a.dot(b.cross(c)) / 6.0;
  }
  return volume;
}

class MeshRoundTrip : public ::testing::TestWithParam<std::string> {};

TEST_P(MeshRoundTrip, KeepsGeometryConnectivityAndWinding) {
  const auto dir = fresh_dir("mesh_rt");
  const auto path = dir / ("tetra" + GetParam());
  const TriangleMesh original = tetrahedron();
  write_mesh(original, path);
  const TriangleMesh loaded = read_mesh(path);
  // STL stores a vertex per face corner: welding must restore 4 shared vertices.
  EXPECT_EQ(loaded.num_vertices(), 4);
  EXPECT_EQ(loaded.num_faces(), 4);
  EXPECT_NEAR(surface_area(loaded), surface_area(original), 1e-9);
  EXPECT_NEAR(signed_volume(loaded), signed_volume(original), 1e-9);
  EXPECT_GT(signed_volume(loaded), 0.0);  // outward winding survives
}

INSTANTIATE_TEST_SUITE_P(Formats, MeshRoundTrip, ::testing::Values(".ply", ".obj", ".stl"));

TEST(MeshIo, ReadsOffWithQuads) {
  const auto dir = fresh_dir("mesh_off");
  const auto path = dir / "square.off";
  std::ofstream(path) << "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";
  const TriangleMesh mesh = read_mesh(path);
  EXPECT_EQ(mesh.num_faces(), 2);  // the quad is triangulated
  EXPECT_NEAR(surface_area(mesh), 1.0, 1e-12);
}

TEST(MeshIo, ReadsPlyPolygonsAndABinaryBodyThatStartsLikeWhiteSpace) {
  const auto dir = fresh_dir("mesh_ply");
  // A binary body whose first byte is '\n' (x = 0.04 as float: 0a d7 23 3d);
  // assimp's PLY reader skipped it and failed an assertion.
  std::ofstream out(dir / "square.ply", std::ios::binary);
  out << "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
         "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const float corners[4][3] = {{0.04f, 0, 0}, {1.04f, 0, 0}, {1.04f, 1, 0}, {0.04f, 1, 0}};
  out.write(reinterpret_cast<const char*>(corners), sizeof corners);
  const unsigned char count = 4;
  const int quad[4] = {0, 1, 2, 3};
  out.write(reinterpret_cast<const char*>(&count), 1);
  out.write(reinterpret_cast<const char*>(quad), sizeof quad);
  out.close();
  const TriangleMesh mesh = read_mesh(dir / "square.ply");
  ASSERT_EQ(mesh.num_vertices(), 4);
  EXPECT_EQ(mesh.num_faces(), 2);  // the quad as a fan
  EXPECT_FLOAT_EQ(static_cast<float>(mesh.vertices(0, 0)), 0.04f);
  EXPECT_NEAR(surface_area(mesh), 1.0, 1e-6);
}

TEST(MeshIo, BadInputNamesTheFile) {
  const auto dir = fresh_dir("mesh_bad");
  const auto expect_error = [](const std::filesystem::path& path, const std::string& fragment) {
    try {
      (void)read_mesh(path);
      ADD_FAILURE() << "no error for " << path;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(path.string()), std::string::npos) << what;
      EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
  };
  expect_error(dir / "missing.ply", "no such file");
  std::ofstream(dir / "mesh.xyz") << "1 2 3\n";
  expect_error(dir / "mesh.xyz", "unsupported mesh extension");
  std::ofstream(dir / "garbage.ply") << "this is not a mesh\n";
  expect_error(dir / "garbage.ply", "not a PLY file");
  const std::string square_header =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n";
  const std::string square_vertices = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n";
  const auto faces_header = [&](int faces) {
    return square_header + "element face " + std::to_string(faces) + "\nproperty list uchar int vertex_indices\nend_header\n";
  };
  std::ofstream(dir / "index_high.ply") << faces_header(1) << square_vertices << "3 0 1 4\n";
  expect_error(dir / "index_high.ply", "face 0: vertex index 4 is out of range (4 vertices)");
  std::ofstream(dir / "index_negative.ply") << faces_header(1) << square_vertices << "3 0 -1 2\n";
  expect_error(dir / "index_negative.ply", "is out of range");
  std::ofstream(dir / "index_huge.ply") << faces_header(1) << square_vertices << "3 0 2147483647 2\n";
  expect_error(dir / "index_huge.ply", "is out of range");
  std::ofstream(dir / "two_indices.ply") << faces_header(1) << square_vertices << "2 0 1\n";
  expect_error(dir / "two_indices.ply", "face 0 has 2 vertex indices");
  std::ofstream(dir / "short_list.ply") << faces_header(1) << square_vertices << "4 0 1 2\n";
  expect_error(dir / "short_list.ply", "PLY body ends");
  std::ofstream(dir / "nan.ply") << faces_header(1) << "0 0 0\n1 nan 0\n1 1 0\n0 1 0\n3 0 1 2\n";
  expect_error(dir / "nan.ply", "vertex 1 is not finite");
  std::ofstream(dir / "letters.ply") << faces_header(1) << "0 0 0\n1 0.01x 0\n1 1 0\n0 1 0\n3 0 1 2\n";
  expect_error(dir / "letters.ply", "'0.01x' in the PLY body is not a number");
  std::ofstream(dir / "many_faces.ply") << faces_header(1000000000) << square_vertices << "3 0 1 2\n";
  expect_error(dir / "many_faces.ply", "declares 1000000000 'face' elements");
  std::ofstream(dir / "cloud.ply") << square_header << "end_header\n" << square_vertices;
  expect_error(dir / "cloud.ply", "no face element");
  std::ofstream(dir / "truncated.off") << "OFF\n4 1 0\n0 0 0\n1 0\n";
  expect_error(dir / "truncated.off", "");
}

TEST(MeshIo, WriteRejectsUnknownExtensionAndLeavesNothing) {
  const auto dir = fresh_dir("mesh_write_bad");
  EXPECT_THROW(write_mesh(tetrahedron(), dir / "tetra.off"), InputError);
  EXPECT_THROW(write_mesh(tetrahedron(), dir / "tetra.xyz"), InputError);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(MeshIo, OutputPathCheckAgreesWithWrite) {
  for (const char* name : {"mesh.ply", "mesh.OBJ", "mesh.stl"}) EXPECT_NO_THROW(check_mesh_output_path(name)) << name;
  for (const char* name : {"mesh.off", "mesh.vtk", "mesh"}) {
    try {
      check_mesh_output_path(name);
      ADD_FAILURE() << name;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("unsupported mesh extension"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace palpate::core
