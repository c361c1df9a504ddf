#include "palpate/core/mesh_io.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>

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
  // Found by the fuzz targets: a list length beyond size_t (its cast was
  // undefined), and an element of no properties counted 10^18 times (skipped
  // one by one, it never ended).
  std::ofstream(dir / "list_huge.ply") << faces_header(1) << square_vertices << "1e30 0 1 2\n";
  expect_error(dir / "list_huge.ply", "PLY body ends");
  std::ofstream(dir / "empty_element.ply") << "ply\nformat ascii 1.0\nelement nothing 1000000000000000000\n"
                                           << faces_header(1).substr(std::string("ply\nformat ascii 1.0\n").size())
                                           << square_vertices << "3 0 1 4\n";
  expect_error(dir / "empty_element.ply", "face 0: vertex index 4 is out of range");
  std::ofstream(dir / "cloud.ply") << square_header << "end_header\n" << square_vertices;
  expect_error(dir / "cloud.ply", "no face element");
  std::ofstream(dir / "truncated.off") << "OFF\n4 1 0\n0 0 0\n1 0\n";
  expect_error(dir / "truncated.off", ":4: vertex 1 needs x y z");
  expect_error(dir, "is a directory");
}

// The malformed files that crashed assimp or passed through it silently, and
// their like: each refused, naming the line or element.
TEST(MeshIo, ObjOffAndStlRefuseMalformedGeometry) {
  const auto dir = fresh_dir("mesh_text_bad");
  int n = 0;
  const auto expect_error = [&](const std::string& extension, const std::string& text, const std::string& fragment) {
    const auto path = dir / ("case" + std::to_string(n++) + extension);
    std::ofstream(path, std::ios::binary) << text;
    try {
      (void)read_mesh(path);
      ADD_FAILURE() << "no error for " << text;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.find(path.string()), 0U) << what;
      EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
  };
  const std::string square = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";
  expect_error(".obj", square + "f 1 2 5\n", ":5: face refers to vertex 5 of 4");
  expect_error(".obj", square + "f 1 2 -7\n", ":5: face refers to vertex");
  expect_error(".obj", square + "f 1 2 2147483648\n", ":5: face refers to vertex 2147483648 of 4");
  expect_error(".obj", square + "f 1 0 2\n", ":5: face corner '0' has no vertex index");
  expect_error(".obj", square + "f 1 abc 2\n", ":5: face corner 'abc'");
  expect_error(".obj", square + "f 1 2\n", ":5: face has 2 corners");
  expect_error(".obj", "v 0 nan 0\n" + square + "f 1 2 3\n", ":1: vertex 1 is not finite");
  expect_error(".obj", "v 0 0.01x 0\n", ":1: vertex value '0.01x' is not a number");
  expect_error(".obj", "v 0 0\n", ":1: vertex has 2 values");
  expect_error(".obj", square, "mesh has no triangles");
  expect_error(".off", "OFF\n1000000000000 1 0\n0 0 0\n", "OFF ends after 1 of 1000000000000 vertices");
  expect_error(".off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 4\n", ":7: vertex index '4' is not a whole number in [0, 4)");
  expect_error(".off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 -1 2\n", "vertex index '-1'");
  expect_error(".off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2\n", ":7: face 0 declares 4 corners and gives 3");
  expect_error(".off", "OFF\n4 1 0\n0 0 0\n1 inf 0\n1 1 0\n0 1 0\n3 0 1 2\n", ":4: vertex 1 is not finite");
  expect_error(".off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n", "OFF ends after 1 of 2 faces");
  expect_error(".off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n", ":8: more data after");
  expect_error(".off", "OFF\n4 -1 0\n", "face count '-1'");
  expect_error(".off", "ply\n", "not an OFF file");
  const std::string facet = "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\nendloop\nendfacet\n";
  expect_error(".stl", "solid t\n" + facet + "facet normal 0 0 1\nouter loop\nvertex 0 0 0\n", "ends inside the facet of line 9");
  expect_error(".stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\n", ":6: ascii STL: facet has 2 vertices");
  expect_error(".stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 nan\nvertex 1 0 0\nvertex 1 1 0\nendloop\nendfacet\n", "line 2: vertex is not finite");
  expect_error(".stl", "solid t\nvertex 0 0 0\n", ":2: ascii STL: 'vertex' outside");
  expect_error(".stl", "solid t\n" + facet + "bogus\n", ":9: ascii STL: unexpected 'bogus'");
  expect_error(".stl", "hello", "not an STL file");
  std::string binary(84, '\0');
  binary[80] = 2;  // two triangles declared, one given
  binary += std::string(50, '\0');
  expect_error(".stl", binary, "binary STL header declares 2 triangles, which need 184 bytes; the file has 134");
  binary = std::string(84, '\0') + std::string(50, '\0');
  binary[80] = 1;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(binary.data() + 84 + 12, &nan, sizeof nan);
  expect_error(".stl", binary, "triangle 0: vertex is not finite");
}

TEST(MeshIo, ReadsObjStatementsItCarriesPast) {
  const auto dir = fresh_dir("mesh_obj");
  const auto path = dir / "square.obj";
  // Relative and slashed corners, a face before its last vertex, and the
  // statements that carry no triangles.
  std::ofstream(path) << "# square\nmtllib a.mtl\no square\nv 0 0 0\nv 1 0 0 1.0\nv 1 1 0 0.5 0.5 0.5\n"
                         "vt 0 0\nvn 0 0 1\ng g0\nusemtl m\ns off\nf 1/1/1 2//1 -1/1\nf 1 3 4\nv 0 1 0\nl 1 2\n";
  const TriangleMesh mesh = read_mesh(path);
  EXPECT_EQ(mesh.num_vertices(), 4);
  EXPECT_EQ(mesh.num_faces(), 2);
  EXPECT_NEAR(surface_area(mesh), 1.0, 1e-12);
}

TEST(MeshIo, ReadsAsciiStlAndBinaryStlWhoseHeaderSaysSolid) {
  const auto dir = fresh_dir("mesh_stl");
  std::ofstream(dir / "ascii.stl") << "solid t\n  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n"
                                      "      vertex 1 0 0\n      vertex 1 1 0\n    endloop\n  endfacet\n"
                                      "  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertex 1 1 0\n"
                                      "      vertex 0 1 0\n    endloop\n  endfacet\nendsolid t\n";
  const TriangleMesh ascii = read_mesh(dir / "ascii.stl");
  EXPECT_EQ(ascii.num_vertices(), 4);
  EXPECT_EQ(ascii.num_faces(), 2);
  EXPECT_NEAR(surface_area(ascii), 1.0, 1e-12);

  std::string binary = "solid but binary";
  binary.resize(84, ' ');
  const std::uint32_t count = 1;
  std::memcpy(binary.data() + 80, &count, sizeof count);
  const float record[12] = {0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 2, 0};
  binary.append(reinterpret_cast<const char*>(record), sizeof record);
  binary.append(2, '\0');
  std::ofstream(dir / "binary.stl", std::ios::binary) << binary;
  const TriangleMesh mesh = read_mesh(dir / "binary.stl");
  EXPECT_EQ(mesh.num_faces(), 1);
  EXPECT_NEAR(surface_area(mesh), 2.0, 1e-12);
}

// The shipped objects written by assimp's exporters read back as the PLY
// reader reads them: the readers agree with another implementation on
// well-formed files.
TEST(MeshIo, ReadsWhatAssimpWritesAsThePlyReaderReadsIt) {
  const auto dir = fresh_dir("mesh_assimp_agree");
  for (const char* name : {"cup-090.ply", "mug-100.ply", "spheres.ply"}) {
    const TriangleMesh original = read_mesh(std::filesystem::path(PALPATE_DATA_DIR) / "objects" / name);
    for (const char* extension : {".obj", ".stl"}) {
      const auto path = dir / (std::string(name) + extension);
      write_mesh(original, path);
      const TriangleMesh loaded = read_mesh(path);
      EXPECT_EQ(loaded.num_faces(), original.num_faces()) << path;
      EXPECT_EQ(loaded.num_vertices(), original.num_vertices()) << path;
      EXPECT_NEAR(surface_area(loaded), surface_area(original), 1e-6 * surface_area(original)) << path;
      EXPECT_NEAR(signed_volume(loaded), signed_volume(original), 1e-6 * std::abs(signed_volume(original))) << path;
    }
  }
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
