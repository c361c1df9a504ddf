// URDF loading: what the model keeps, and bad input named in one line.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "palpate/core/input_error.hpp"
#include "palpate/core/text_file.hpp"
#include "palpate/sim/urdf_loader.hpp"
#include "sim_test_robots.hpp"
#include "support/scratch_dir.hpp"

namespace palpate::sim {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

std::filesystem::path test_dir() { return palpate::testing::fresh_test_dir(); }

/// The message of the InputError that loading `urdf` from a file throws.
std::string load_error(const std::string& urdf, std::filesystem::path* file = nullptr) {
  const std::filesystem::path path = test::write_file(test_dir(), "robot.urdf", urdf);
  if (file) *file = path;
  try {
    (void)load_urdf(path);
  } catch (const core::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return {};
}

std::string one_joint(const std::string& joint_body, const std::string& child_inertial =
                                                         R"(<inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>)") {
  return R"(<robot name="r"><link name="a"/><link name="b">)" + child_inertial +
         R"(</link><joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>)" +
         joint_body + "</joint></robot>";
}

TEST(UrdfLoader, MalformedXmlNamesFileAndLine) {
  std::filesystem::path file;
  const std::string message = load_error("<robot name=\"r\">\n  <link name=\"a\">\n  </lnk>\n</robot>\n", &file);
  EXPECT_THAT(message, AllOf(HasSubstr(file.string()), HasSubstr("XML error"), HasSubstr(":3:")));
}

TEST(UrdfLoader, InvalidUtf8IsRefusedBeforeTheXmlParser) {
  // TinyXML reads past the end of the text on a truncated sequence.
  std::filesystem::path file;
  const std::string message = load_error("<robot name=\"r\">\n  <link name=\"a\xF0\xFF\"/>\n</robot>\n", &file);
  EXPECT_THAT(message, AllOf(HasSubstr(file.string() + ":2:"), HasSubstr("not valid UTF-8")));
}

TEST(UrdfLoader, NoRobotElement) {
  EXPECT_THAT(load_error("<model/>"), HasSubstr("no <robot> element"));
}

TEST(UrdfLoader, RevoluteJointWithoutLimits) {
  std::filesystem::path file;
  const std::string message = load_error(one_joint(""), &file);
  EXPECT_THAT(message, AllOf(HasSubstr(file.string()), HasSubstr("[j]"), HasSubstr("limits")));
}

TEST(UrdfLoader, RevoluteJointWithEmptyRange) {
  // urdfdom accepts <limit> without lower/upper and sets both to 0.
  EXPECT_THAT(load_error(one_joint(R"(<limit effort="1" velocity="1"/>)")),
              AllOf(HasSubstr("joint 'j'"), HasSubstr("lower < upper")));
}

TEST(UrdfLoader, ZeroEffortLimit) {
  EXPECT_THAT(load_error(one_joint(R"(<limit lower="-1" upper="1" effort="0" velocity="1"/>)")),
              AllOf(HasSubstr("joint 'j'"), HasSubstr("effort limit must be positive")));
}

TEST(UrdfLoader, ContinuousJointIsRejected) {
  std::string urdf = one_joint("");
  urdf.replace(urdf.find("revolute"), 8, "continuous");
  EXPECT_THAT(load_error(urdf), AllOf(HasSubstr("joint 'j'"), HasSubstr("continuous is not supported")));
}

TEST(UrdfLoader, ZeroMass) {
  std::filesystem::path file;
  const std::string message = load_error(
      one_joint(R"(<limit lower="-1" upper="1" effort="1" velocity="1"/>)",
                R"(<inertial><mass value="0"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>)"),
      &file);
  EXPECT_THAT(message, AllOf(HasSubstr(file.string()), HasSubstr("link 'b'"), HasSubstr("mass must be positive")));
}

TEST(UrdfLoader, NegativeMass) {
  EXPECT_THAT(load_error(one_joint(R"(<limit lower="-1" upper="1" effort="1" velocity="1"/>)",
                                   R"(<inertial><mass value="-2"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>)")),
              AllOf(HasSubstr("link 'b'"), HasSubstr("mass must be positive, got -2")));
}

TEST(UrdfLoader, MasslessLinkOnRevoluteJoint) {
  EXPECT_THAT(load_error(one_joint(R"(<limit lower="-1" upper="1" effort="1" velocity="1"/>)", "")),
              AllOf(HasSubstr("link 'b' is moved by joint 'j'"), HasSubstr("positive mass")));
}

TEST(UrdfLoader, UnphysicalInertia) {
  // Principal moments 1, 1, 3 break I1 + I2 ≥ I3.
  EXPECT_THAT(load_error(one_joint(R"(<limit lower="-1" upper="1" effort="1" velocity="1"/>)",
                                   R"(<inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="3" ixy="0" ixz="0" iyz="0"/></inertial>)")),
              AllOf(HasSubstr("link 'b'"), HasSubstr("triangle inequality")));
  EXPECT_THAT(load_error(one_joint(R"(<limit lower="-1" upper="1" effort="1" velocity="1"/>)",
                                   R"(<inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="2" ixz="0" iyz="0"/></inertial>)")),
              AllOf(HasSubstr("link 'b'"), HasSubstr("not positive definite")));
}

TEST(UrdfLoader, MissingMeshNamesUrdfAndMesh) {
  std::filesystem::path file;
  const std::string message =
      load_error(R"(<robot name="r"><link name="a"><collision><geometry><mesh filename="meshes/nowhere.stl"/></geometry></collision></link></robot>)",
                 &file);
  EXPECT_THAT(message, AllOf(HasSubstr(file.string()), HasSubstr("link 'a'"), HasSubstr("nowhere.stl")));
}

TEST(UrdfLoader, NonPositiveShapeSize) {
  EXPECT_THAT(load_error(R"(<robot name="r"><link name="a"><collision><geometry><box size="0.1 0 0.1"/></geometry></collision></link></robot>)"),
              AllOf(HasSubstr("link 'a'"), HasSubstr("box size y must be positive")));
}

TEST(UrdfLoader, BadTactileValue) {
  EXPECT_THAT(load_error("<robot name=\"r\">\n<palpate tactile=\"some\"/>\n<link name=\"a\"/></robot>"),
              AllOf(HasSubstr(":2:"), HasSubstr("\"all\" or \"none\"")));
}

// urdfdom accepts a joint that leads back to an ancestor; the converter
// walked such a loop without end.
TEST(UrdfLoader, JointCycleIsRefused) {
  const std::filesystem::path hand = std::filesystem::path(PALPATE_DATA_DIR) / "robots" / "allegro.urdf";
  std::string urdf = core::read_text_file(hand, "URDF");
  const std::string loop = R"(<joint name="loop" type="fixed"><parent link="index_link_0"/><child link="palm"/></joint>)";
  urdf.insert(urdf.rfind("</robot>"), loop);
  try {
    (void)parse_urdf(urdf, "loop.urdf");
    ADD_FAILURE() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("loop.urdf"), HasSubstr("link 'palm' is the child of two joints"),
                                HasSubstr("a URDF must be a tree")))
        << e.what();
  }
}

// A joint from a link to itself: urdfdom kept the model alive for ever (a
// fuzz finding) and the link, unreachable from the root, was silently dropped.
TEST(UrdfLoader, JointFromALinkToItselfIsRefused) {
  const std::filesystem::path hand = std::filesystem::path(PALPATE_DATA_DIR) / "robots" / "allegro.urdf";
  std::string urdf = core::read_text_file(hand, "URDF");
  const std::size_t joint = urdf.find("<joint name=\"index_joint_1\"");
  ASSERT_NE(joint, std::string::npos);
  const std::size_t parent = urdf.find("<parent link=\"", joint);
  const std::size_t end = urdf.find("\"/>", parent);
  urdf.replace(parent, end + 3 - parent, "<parent link=\"index_link_1\"/>");
  try {
    (void)parse_urdf(urdf, "self.urdf");
    ADD_FAILURE() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("joint 'index_joint_1' closes a loop: link 'index_link_1' is its own ancestor"))
        << e.what();
  }
}

TEST(UrdfLoader, LinkWithTwoParentsOrInALoopIsRefused) {
  const std::string urdf = one_joint(R"(<limit lower="-1" upper="1" effort="1" velocity="1"/>)");
  const std::string open = urdf.substr(0, urdf.size() - std::string("</robot>").size());
  EXPECT_THAT(load_error(open + R"(<joint name="k" type="fixed"><parent link="a"/><child link="b"/></joint></robot>)"),
              HasSubstr("link 'b' is the child of two joints, 'j' and 'k'"));
  EXPECT_THAT(load_error(open + R"(<joint name="k" type="fixed"><parent link="b"/><child link="a"/></joint></robot>)"),
              HasSubstr("closes a loop"));
}

TEST(UrdfLoader, LongChainLoads) {
  std::string urdf = R"(<robot name="chain"><link name="l0"/>)";
  for (int i = 1; i <= 20000; ++i) {
    urdf += "<link name=\"l" + std::to_string(i) + "\"/><joint name=\"j" + std::to_string(i) +
            "\" type=\"fixed\"><parent link=\"l" + std::to_string(i - 1) + "\"/><child link=\"l" + std::to_string(i) +
            "\"/></joint>";
  }
  urdf += "</robot>";
  EXPECT_EQ(parse_urdf(urdf, "chain.urdf").num_links(), 20001);
}

TEST(UrdfLoader, MissingFile) {
  EXPECT_THROW((void)load_urdf(test_dir() / "absent.urdf"), core::InputError);
}

TEST(UrdfLoader, KeepsFileOrderDepthFirstAndTactileOverrides) {
  // Joints named against alphabetical order: q must follow the file.
  const std::string inertial =
      R"(<inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>)";
  const std::string limit = R"(<axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="2" velocity="3"/>)";
  const std::string urdf = R"(<robot name="r"><palpate tactile="all"/>
    <link name="root"/>
    <link name="b1">)" + inertial + R"(</link>
    <link name="b2">)" + inertial + R"(<palpate tactile="false"/></link>
    <link name="a1">)" + inertial + R"(</link>
    <joint name="z_first" type="revolute"><parent link="root"/><child link="b1"/>)" + limit + R"(</joint>
    <joint name="a_third" type="revolute"><parent link="root"/><child link="a1"/>)" + limit + R"(<dynamics damping="0.5" friction="0.25"/></joint>
    <joint name="m_second" type="revolute"><parent link="b1"/><child link="b2"/>)" + limit + R"(</joint>
  </robot>)";
  const RobotModel model = parse_urdf(urdf, "inline.urdf");
  ASSERT_EQ(model.num_links(), 4);
  EXPECT_EQ(model.links[0].name, "root");
  EXPECT_EQ(model.links[1].name, "b1");
  EXPECT_EQ(model.links[2].name, "b2");
  EXPECT_EQ(model.links[3].name, "a1");
  ASSERT_EQ(model.num_dofs(), 3);
  EXPECT_EQ(model.dof_joint(0).name, "z_first");
  EXPECT_EQ(model.dof_joint(1).name, "m_second");
  EXPECT_EQ(model.dof_joint(2).name, "a_third");
  for (int j = 0; j < 3; ++j) EXPECT_EQ(model.joints[j].child_link, j + 1);
  EXPECT_EQ(model.links[2].parent, 1);
  EXPECT_TRUE(model.links[1].tactile);
  EXPECT_FALSE(model.links[2].tactile);
  EXPECT_DOUBLE_EQ(model.dof_joint(2).damping_N_m_s, 0.5);
  EXPECT_DOUBLE_EQ(model.dof_joint(2).friction_N_m, 0.25);
  EXPECT_DOUBLE_EQ(model.dof_joint(0).effort_N_m, 2.0);
  EXPECT_EQ(model.find_link("a1"), 3);
  EXPECT_EQ(model.find_link("nope"), std::nullopt);
}

TEST(UrdfLoader, InertialFrameIsExpressedInLinkAxes) {
  const RobotModel model = parse_urdf(test::pendulum_urdf(), "pendulum.urdf");
  const LinkInertia& inertia = model.links[1].inertia;
  EXPECT_TRUE(inertia.com_link_m.isApprox(Eigen::Vector3d(0.1, 0.02, -0.2)));
  // Rotating the tensor keeps its trace and makes it symmetric.
  EXPECT_NEAR(inertia.inertia_link_kg_m2.trace(), 0.009, 1e-15);
  EXPECT_TRUE(inertia.inertia_link_kg_m2.isApprox(inertia.inertia_link_kg_m2.transpose(), 1e-14));
  EXPECT_FALSE(inertia.inertia_link_kg_m2.isDiagonal(1e-6));
}

TEST(UrdfLoader, MeshCollisionRelativeToUrdf) {
  const std::filesystem::path dir = test_dir();
  // A unit-less tetrahedron, scaled to 2 cm by the URDF.
  test::write_file(dir / "meshes", "tetra.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  const std::filesystem::path file = test::write_file(
      dir, "robot.urdf",
      R"(<robot name="r"><link name="a"><collision><geometry><mesh filename="meshes/tetra.obj" scale="0.02 0.02 0.02"/></geometry></collision></link></robot>)");
  const RobotModel model = load_urdf(file);
  ASSERT_EQ(model.links[0].collisions.size(), 1u);
  const auto& mesh = std::get<MeshGeometry>(model.links[0].collisions[0].geometry);
  EXPECT_EQ(mesh.mesh.num_vertices(), 4);
  EXPECT_NEAR(mesh.mesh.vertices.maxCoeff(), 0.02, 1e-12);
}

}  // namespace
}  // namespace palpate::sim
