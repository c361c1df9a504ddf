// Generating the objects: deterministic, valid before writing, and equal to
// the committed files byte for byte (so data/objects/ is up to date).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <stdexcept>

#include "palpate/geometry/mesh_validity.hpp"
#include "palpate/objects/object_catalog.hpp"
#include "support/scratch_dir.hpp"

namespace palpate::objects {
namespace {

namespace fs = std::filesystem;

std::string file_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class GeneratedObjectTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    dir_ = testing::fresh_test_dir();
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_P(GeneratedObjectTest, IsDeterministicAndWatertight) {
  const GeneratedObject first = generate_object(GetParam());
  const GeneratedObject second = generate_object(GetParam());
  EXPECT_EQ(first.truth.mesh.vertices, second.truth.mesh.vertices);
  EXPECT_EQ(first.truth.mesh.faces, second.truth.mesh.faces);
  ASSERT_EQ(first.truth.regions.size(), second.truth.regions.size());
  for (const auto& [name, region] : first.truth.regions) {
    EXPECT_EQ(region.vertices, second.truth.regions.at(name).vertices) << name;
    EXPECT_EQ(region.faces, second.truth.regions.at(name).faces) << name;
  }
  const geometry::MeshValidity validity = geometry::check_mesh_validity(first.truth.mesh);
  EXPECT_TRUE(validity.watertight()) << validity.first_failure();
  EXPECT_EQ(first.truth.name, GetParam());
  EXPECT_FALSE(first.description.empty());
  EXPECT_EQ(first.region_descriptions.size(), first.truth.regions.size());
}

TEST_P(GeneratedObjectTest, WritesTheCommittedFilesByteForByte) {
  write_generated_object(generate_object(GetParam()), dir_);
  int files = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir_)) {
    const fs::path committed = fs::path(PALPATE_DATA_DIR) / "objects" / entry.path().filename();
    ASSERT_TRUE(fs::exists(committed)) << committed << " is not committed: run palpate objects";
    EXPECT_TRUE(file_bytes(entry.path()) == file_bytes(committed))
        << committed << " is out of date: run palpate objects";
    ++files;
  }
  EXPECT_GE(files, 2);  // the mesh and the YAML at least
}

INSTANTIATE_TEST_SUITE_P(Catalog, GeneratedObjectTest, ::testing::ValuesIn(object_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for (char& c : name) c = (c == '-') ? '_' : c;
                           return name;
                         });

TEST(ObjectCatalog, UnknownNamesAreRejectedWithTheKnownOnes) {
  try {
    static_cast<void>(generate_object("teapot"));
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("teapot"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("cup4"), std::string::npos);
  }
  EXPECT_THROW(static_cast<void>(cup_params(5)), std::invalid_argument);
}

}  // namespace
}  // namespace palpate::objects
