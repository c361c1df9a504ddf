// Hundreds of malformed inputs, made here, given to every command as a user
// would give them: each must be refused by the README's contract (exit code 2,
// one line "palpate: error: ..." naming the file or option at fault) with
// nothing written where the command was told to write. The inputs are
// mutations of small valid files, each mutation one that no reader may
// accept; the tally by command and class is printed at the end.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "palpate/core/cloud_io.hpp"
#include "palpate/core/mesh_io.hpp"
#include "palpate/core/text_file.hpp"
#include "support/cli_run.hpp"
#include "support/scratch_dir.hpp"

namespace palpate::testing {
namespace {

namespace fs = std::filesystem;

const fs::path kData = PALPATE_DATA_DIR;

struct Case {
  std::string command;  // for the tally
  std::string kind;     // class of malformation, for the tally
  std::string arguments;
  std::string culprit;  // the error line must contain it
};

std::string binary_file(const fs::path& path) { return core::read_text_file(path, "test"); }

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// A scene's YAML with its relative paths made absolute, so that the scene
/// can be written anywhere.
std::string absolute_scene(const std::string& scene_name) {
  std::string text = core::read_text_file(kData / "scenes" / scene_name, "scene");
  text = std::regex_replace(text, std::regex(R"(\.\./)"), kData.string() + "/");
  return text;
}

class Campaign {
 public:
  explicit Campaign(fs::path root) : root_(std::move(root)) {}

  /// A fresh input path for case n.
  fs::path input(const std::string& name) { return root_ / "in" / (std::to_string(inputs_++) + "-" + name); }
  /// The directory where case n's outputs go; it must stay empty.
  [[nodiscard]] fs::path out_dir(std::size_t n) const { return root_ / "out" / std::to_string(n); }
  /// "{out}" in the arguments becomes the case's output directory.
  void add(std::string command, std::string kind, std::string arguments, std::string culprit) {
    std::string line = command + " " + arguments;
    cases_.push_back({std::move(command), std::move(kind), std::move(line), std::move(culprit)});
  }
  [[nodiscard]] std::size_t size() const { return cases_.size(); }

  void run_all() {
    std::map<std::string, std::map<std::string, int>> tally;
    for (std::size_t n = 0; n < cases_.size(); ++n) {
      const Case& c = cases_[n];
      const fs::path out = out_dir(n);
      fs::create_directories(out);
      const std::string arguments = std::regex_replace(c.arguments, std::regex(R"(\{out\})"), out.string());
      const fs::path scratch = root_ / "scratch";
      fs::create_directories(scratch);
      const CliResult result = run_palpate(arguments, scratch);
      const bool one_line = std::count(result.err.begin(), result.err.end(), '\n') == 1;
      const bool ok = result.exit_code == 2 && one_line && result.err.starts_with("palpate: error: ") &&
                      result.err.find(c.culprit) != std::string::npos && fs::is_empty(out);
      EXPECT_TRUE(ok) << "case " << n << " (" << c.command << ", " << c.kind << "): palpate " << arguments
                      << "\n  exit " << result.exit_code << ", stderr: " << result.err << "  expected to name: "
                      << c.culprit << (fs::is_empty(out) ? "" : "\n  and it wrote into " + out.string());
      ++tally[c.command][c.kind];
    }
    int total = 0;
    std::cout << "malformed inputs by command and class:\n";
    for (const auto& [command, kinds] : tally) {
      int sum = 0;
      for (const auto& [kind, count] : kinds) sum += count;
      std::cout << "  " << command << ": " << sum << " (";
      bool first = true;
      for (const auto& [kind, count] : kinds) {
        std::cout << (first ? "" : ", ") << kind << " " << count;
        first = false;
      }
      std::cout << ")\n";
      total += sum;
    }
    std::cout << "  total: " << total << "\n";
  }

 private:
  fs::path root_;
  int inputs_ = 0;
  std::vector<Case> cases_;
};

// --- clouds -----------------------------------------------------------------

core::TactileCloud small_cloud() {
  core::TactileCloud cloud;
  for (int i = 0; i < 60; ++i) {
    core::TactileSample sample;
    sample.position = Eigen::Vector3d(0.01 * (i % 8), 0.01 * (i / 8), 0.001 * std::sin(i));
    sample.normal = Eigen::Vector3d::UnitZ();
    sample.force_N = 0.5;
    sample.t_s = 0.01 * i;
    sample.link = i % 4;
    cloud.samples.push_back(sample);
  }
  return cloud;
}

const char* kAsciiPcdHeader = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\n"
                              "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n";
const char* kAsciiPlyHeader = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                              "property float z\nend_header\n";
const char* kThreePoints = "0 0 0\n0.01 0 0\n0 0.01 0\n";

/// Malformed clouds: (file, class, what the error must name beyond the file).
std::vector<std::pair<fs::path, std::string>> malformed_clouds(Campaign& campaign, const fs::path& base_dir) {
  std::vector<std::pair<fs::path, std::string>> clouds;
  const auto add = [&](const std::string& name, const std::string& text, const std::string& kind) {
    const fs::path path = campaign.input(name);
    write(path, text);
    clouds.emplace_back(path, kind);
  };
  core::write_cloud(small_cloud(), base_dir / "cloud.pcd");
  core::write_cloud(small_cloud(), base_dir / "cloud.ply");
  for (const char* extension : {".pcd", ".ply"}) {
    const std::string whole = binary_file(base_dir / (std::string("cloud") + extension));
    for (const double fraction : {0.2, 0.5, 0.8, 0.97}) {
      add(std::string("cut") + extension, whole.substr(0, static_cast<std::size_t>(fraction * whole.size())),
          "truncated");
    }
    add(std::string("empty") + extension, "", "not the format");
    add(std::string("text") + extension, "hello, world\n", "not the format");
  }
  const std::string pcd_body = std::string(kAsciiPcdHeader) + kThreePoints;
  for (const char* count : {"4", "1000000", "4294967295", "1099511627776"}) {
    add("count.pcd", replaced(replaced(pcd_body, "WIDTH 3", std::string("WIDTH ") + count), "POINTS 3",
                              std::string("POINTS ") + count),
        "counts beyond the file");
  }
  add("points.pcd", replaced(pcd_body, "POINTS 3", "POINTS 2"), "inconsistent header");
  add("fields.pcd", replaced(pcd_body, "SIZE 4 4 4", "SIZE 4 4"), "inconsistent header");
  add("type.pcd", replaced(pcd_body, "TYPE F F F", "TYPE F Q F"), "inconsistent header");
  add("data.pcd", replaced(pcd_body, "DATA ascii", "DATA zipped"), "inconsistent header");
  add("nodata.pcd", replaced(pcd_body, "DATA ascii\n", ""), "inconsistent header");
  add("noxyz.pcd", replaced(pcd_body, "FIELDS x y z", "FIELDS a b c"), "inconsistent header");
  add("width.pcd", replaced(pcd_body, "WIDTH 3", "WIDTH 3x"), "not a number");
  const std::string ply_body = std::string(kAsciiPlyHeader) + kThreePoints;
  for (const char* count : {"4", "1000000", "1099511627776"})
    add("count.ply", replaced(ply_body, "vertex 3", std::string("vertex ") + count), "counts beyond the file");
  add("format.ply", replaced(ply_body, "ascii 1.0", "ebcdic 1.0"), "inconsistent header");
  add("property.ply", replaced(ply_body, "float y", "quaternion y"), "inconsistent header");
  add("noend.ply", replaced(ply_body, "end_header\n", ""), "inconsistent header");
  add("nox.ply", replaced(ply_body, "float x", "float u"), "inconsistent header");
  for (const char* word : {"nan", "inf", "-inf"}) {
    add("nonfinite.pcd", replaced(pcd_body, "0.01 0 0", std::string(word) + " 0 0"), "non-finite");
    add("nonfinite.ply", replaced(ply_body, "0.01 0 0", std::string("0 ") + word + " 0"), "non-finite");
  }
  for (const char* word : {"0.01x", "abc", "1e", "--1", "0x10", "1,5"}) {
    add("word.pcd", replaced(pcd_body, "0.01 0 0", std::string(word) + " 0 0"), "not a number");
    add("word.ply", replaced(ply_body, "0.01 0 0", std::string(word) + " 0 0"), "not a number");
  }
  return clouds;
}

// --- meshes -----------------------------------------------------------------

std::vector<std::pair<fs::path, std::string>> malformed_meshes(Campaign& campaign) {
  std::vector<std::pair<fs::path, std::string>> meshes;
  const auto add = [&](const std::string& name, const std::string& text, const std::string& kind) {
    const fs::path path = campaign.input(name);
    write(path, text);
    meshes.emplace_back(path, kind);
  };
  const std::string ply_header =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 2\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string vertices = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n";
  const std::string ply = ply_header + vertices + "3 0 1 2\n3 0 2 3\n";
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n";
  const std::string off = "OFF\n4 2 0\n" + vertices + "3 0 1 2\n3 0 2 3\n";
  const std::string stl = "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\n"
                          "endloop\nendfacet\nendsolid s\n";
  for (const char* index : {"4", "-1", "2147483647", "4294967296", "1.5"}) {
    add("index.ply", replaced(ply, "3 0 2 3", std::string("3 0 2 ") + index), "index out of range");
    add("index.off", replaced(off, "3 0 2 3", std::string("3 0 2 ") + index), "index out of range");
  }
  for (const char* index : {"5", "-5", "0", "2147483648", "x"}) add("index.obj", replaced(obj, "f 1 3 4", std::string("f 1 3 ") + index), "index out of range");
  for (const char* word : {"nan", "inf"}) {
    add("nan.ply", replaced(ply, "1 0 0\n", std::string("1 ") + word + " 0\n"), "non-finite");
    add("nan.obj", replaced(obj, "v 1 0 0", std::string("v 1 ") + word + " 0"), "non-finite");
    add("nan.off", replaced(off, "1 0 0\n", std::string("1 ") + word + " 0\n"), "non-finite");
    add("nan.stl", replaced(stl, "vertex 1 0 0", std::string("vertex 1 ") + word + " 0"), "non-finite");
  }
  add("corners.ply", replaced(ply, "3 0 2 3", "2 0 2"), "too few corners");
  add("corners.obj", replaced(obj, "f 1 3 4", "f 1 3"), "too few corners");
  add("corners.off", replaced(off, "3 0 2 3", "2 0 2"), "too few corners");
  add("list.ply", replaced(ply, "3 0 2 3", "5 0 2 3"), "truncated");
  add("list.off", replaced(off, "3 0 2 3", "5 0 2 3"), "truncated");
  for (const char* count : {"5", "1000000", "1099511627776"}) {
    add("count.ply", replaced(ply, "vertex 4", std::string("vertex ") + count), "counts beyond the file");
    add("count.off", replaced(off, "4 2 0", std::string(count) + " 2 0"), "counts beyond the file");
  }
  add("faces.off", replaced(off, "4 2 0", "4 3 0"), "truncated");
  add("more.off", off + "3 1 2 3\n", "inconsistent header");
  add("word.obj", replaced(obj, "v 1 0 0", "v 1 0.01x 0"), "not a number");
  add("word.off", replaced(off, "1 0 0\n", "1 0.01x 0\n"), "not a number");
  add("word.stl", replaced(stl, "vertex 1 0 0", "vertex 1 abc 0"), "not a number");
  add("cut.stl", stl.substr(0, stl.find("endloop")), "truncated");
  add("loop.stl", replaced(stl, "vertex 1 1 0\n", ""), "too few corners");
  std::string binary_stl(84, '\0');
  binary_stl[80] = 3;
  binary_stl += std::string(50, '\0');
  add("binary.stl", binary_stl, "counts beyond the file");
  add("empty.obj", "", "no triangles");
  add("points.obj", "v 0 0 0\nv 1 0 0\n", "no triangles");
  for (const char* extension : {".ply", ".off", ".stl"}) add(std::string("garbage") + extension, "\x01\x02garbage\n", "not the format");
  add("mesh.vtk", ply, "unsupported format");
  return meshes;
}

// --- YAML files -------------------------------------------------------------

/// Object metadata YAML that is wrong: (text, class, what the error names).
std::vector<std::tuple<std::string, std::string, std::string>> malformed_objects(const fs::path& mesh) {
  const std::string good = "name: plate\nunits: m\nmesh: " + mesh.string() +
                           "\nregions:\n  all_of_it:\n    mesh: " + mesh.string() +
                           "\nbump: {center: [0, 0, 0], radius: 0.01, height: 0.005}\n";
  std::vector<std::tuple<std::string, std::string, std::string>> objects = {
      {replaced(good, "units: m", "units: mm"), "bad value", "units"},
      {replaced(good, "units: m\n", ""), "missing key", "units"},
      {replaced(good, "name: plate\n", ""), "missing key", "name"},
      {replaced(good, "mesh: " + mesh.string() + "\nregions", "mesh: missing.ply\nregions"), "missing file", "missing.ply"},
      {replaced(good, "name: plate", "name: plate\nname: again"), "duplicate key", "given twice"},
      {replaced(good, "name: plate", "name: plate\ncolour: red"), "unknown key", "colour"},
      {replaced(good, "name: plate", "name: [plate"), "malformed YAML", ""},
      {replaced(good, "radius: 0.01", "radius: -0.01"), "bad value", "radius"},
      {replaced(good, "radius: 0.01", "radius: abc"), "wrong type", "radius"},
      {replaced(good, "center: [0, 0, 0]", "center: [0, 0]"), "wrong type", "center"},
      {replaced(good, "height: 0.005", "height: .nan"), "non-finite", "height"},
      {replaced(good, "mesh: " + mesh.string() + "\nbump", "mesh: [1, 2]\nbump"), "wrong type", "mesh"},
      {"- just\n- a list\n", "wrong type", ""},
      {"", "empty", ""},
  };
  return objects;
}

/// Scene edits: (edited scene text, class, what the error names).
std::vector<std::tuple<std::string, std::string, std::string>> malformed_scenes(const std::string& good) {
  std::vector<std::tuple<std::string, std::string, std::string>> scenes = {
      {replaced(good, "duration_s: 30", "duration_s: -1"), "bad value", "duration_s"},
      {replaced(good, "duration_s: 30", "duration_s: 1e9"), "bad value", "duration_s"},
      {replaced(good, "duration_s: 30", "duration_s: .nan"), "non-finite", "duration_s"},
      {replaced(good, "duration_s: 30", "duration_s: long"), "wrong type", "duration_s"},
      {replaced(good, "duration_s: 30\n", ""), "missing key", "duration_s"},
      {replaced(good, "seed: 1", "seed: -1"), "bad value", "seed"},
      {replaced(good, "seed: 1", "seed: 1.5"), "wrong type", "seed"},
      {replaced(good, "friction: 0.4", "friction: -2"), "bad value", "friction"},
      {replaced(good, "friction: 0.4", "friction: 0.4\nfriction: 0.5"), "duplicate key", "given twice"},
      {replaced(good, "seed: 1", "seed: 1\ncolour: red"), "unknown key", "colour"},
      {replaced(good, "name: active", "name: passive"), "bad value", "passive"},
      {replaced(good, "arm_stiffness_N_m: 3000", "arm_stiffness_N_m: -3000"), "bad value", "arm_stiffness_N_m"},
      {replaced(good, "arm_stiffness_N_m: 3000", "arm_stiffnes_N_m: 3000"), "unknown key", "arm_stiffnes_N_m"},
      {replaced(good, "arm_stiffness_N_m: 3000", "arm_stiffness_N_m: stiff"), "wrong type", "arm_stiffness_N_m"},
      {replaced(good, "lwr_a2: -0.6", "lwr_a2: -60"), "bad value", "lwr_a2"},
      {replaced(good, "lwr_a2: -0.6", "lwr_a9: -0.6"), "unknown key", "lwr_a9"},
      {replaced(good, "mount_link: lwr_link_7", "mount_link: lwr_link_9"), "bad value", "lwr_link_9"},
      {replaced(good, "xyz: [-0.012, 0, 0.30]", "xyz: [-0.012, 0]"), "wrong type", "xyz"},
      {replaced(good, "xyz: [-0.012, 0, 0.30]", "xyz: [-0.012, 0, .inf]"), "non-finite", "xyz"},
      {replaced(good, "until_touching: [index_link_0", "until_touching: [index_link_99"), "bad value", "index_link_99"},
      {replaced(good, "rpy: [3.14159265, 0, 0]}", "rpy: [3.14159265, 0, 0], speed: 3}"), "unknown key", "speed"},
      {replaced(good, "references:\n", "references: 3\nold_references:\n"), "wrong type", "references"},
      {replaced(good, "name: exp2-cup4", "name: [exp2"), "malformed YAML", ""},
      {replaced(good, "  mount_link", "\tmount_link"), "malformed YAML", ""},
      {replaced(good, "mesh: " + kData.string() + "/objects/cup4.ply", "mesh: /nonexistent/cup.ply"), "missing file", "/nonexistent/cup.ply"},
      {replaced(good, "mesh: " + kData.string() + "/objects/cup4.ply", "mesh: " + kData.string() + "/objects"), "directory", "is a directory"},
      {replaced(good, "hand: " + kData.string() + "/robots/allegro.urdf", "hand: /nonexistent/hand.urdf"), "missing file", "/nonexistent/hand.urdf"},
      {"", "empty", ""},
      {"[1, 2, 3]\n", "wrong type", ""},
  };
  return scenes;
}

/// URDF edits of the Allegro hand: (text, class); the error names the URDF.
std::vector<std::pair<std::string, std::string>> malformed_urdfs() {
  const std::string good = core::read_text_file(kData / "robots" / "allegro.urdf", "URDF");
  const std::size_t inertia = good.find("<mass value=\"");
  const std::string mass = good.substr(inertia, good.find("/>", inertia) + 2 - inertia);
  std::vector<std::pair<std::string, std::string>> urdfs = {
      {replaced(good, "</robot>", R"(<joint name="loop" type="fixed"><parent link="index_link_0"/><child link="palm"/></joint></robot>)"), "joint cycle"},
      {replaced(good, "</robot>", R"(<joint name="self" type="fixed"><parent link="index_tip"/><child link="index_tip"/></joint></robot>)"), "joint cycle"},
      {replaced(good, mass, "<mass value=\"-1\"/>"), "bad value"},
      {replaced(good, mass, "<mass value=\"0\"/>"), "bad value"},
      {replaced(good, mass, "<mass value=\"nan\"/>"), "non-finite"},
      {replaced(good, "</robot>", R"(<joint name="orphan" type="fixed"><parent link="nowhere"/><child link="palm"/></joint></robot>)"), "bad reference"},
      {good.substr(0, good.size() / 2), "truncated"},
      {good.substr(0, good.size() / 5), "truncated"},
      {replaced(good, "<robot", "<robt"), "malformed XML"},
      {"", "empty"},
      {"not xml at all", "malformed XML"},
  };
  return urdfs;
}

TEST(MalformedInputCampaign, EveryCommandRefusesEveryMalformedInputCleanly) {
  const fs::path root = fresh_dir("malformed_campaign");
  Campaign campaign(root);
  const fs::path base = root / "base";
  fs::create_directories(base);
  const fs::path cup_yaml = kData / "objects" / "cup4.yaml";
  const std::string scene_good = absolute_scene("exp2-cup4.yaml");

  // Clouds, to every command that reads one.
  for (const auto& [cloud, kind] : malformed_clouds(campaign, base)) {
    const std::string c = quoted(cloud);
    campaign.add("reconstruct", kind, c + " --method poisson --out {out}/mesh.ply", cloud.string());
    campaign.add("evaluate", kind, "--gt " + quoted(cup_yaml) + " --cloud " + c + " --out {out}/metrics.json", cloud.string());
    campaign.add("bump", kind, c + " --out {out}/bump.json", cloud.string());
  }
  campaign.add("evaluate", "missing file", "--gt " + quoted(cup_yaml) + " --cloud /nonexistent.pcd --out {out}/m.json", "/nonexistent.pcd");
  campaign.add("bump", "directory", quoted(base) + " --out {out}/b.json", "is a directory");

  // Meshes: as ground truth and as a scene's object.
  const fs::path good_cloud = base / "cloud.pcd";
  for (const auto& [mesh, kind] : malformed_meshes(campaign)) {
    campaign.add("evaluate", kind, "--gt " + quoted(mesh) + " --cloud " + quoted(good_cloud) + " --out {out}/m.json",
                 mesh.string());
    const fs::path scene = campaign.input("mesh-scene.yaml");
    write(scene, replaced(scene_good, kData.string() + "/objects/cup4.ply", mesh.string()));
    campaign.add("explore", kind, quoted(scene) + " --out {out}/run", mesh.string());
  }

  // Object metadata: as ground truth and as a bump's truth.
  core::write_mesh(core::read_mesh(kData / "objects" / "table-bump.ply"), base / "plate.ply");
  for (const auto& [text, kind, culprit] : malformed_objects(base / "plate.ply")) {
    const fs::path object = campaign.input("object.yaml");
    write(object, text);
    const std::string named = culprit.empty() ? object.string() : culprit;
    campaign.add("evaluate", kind, "--gt " + quoted(object) + " --cloud " + quoted(good_cloud) + " --out {out}/m.json", named);
    campaign.add("bump", kind, quoted(good_cloud) + " --truth " + quoted(object) + " --out {out}/b.json", named);
  }

  // Scenes and the URDFs they name.
  for (const auto& [text, kind, culprit] : malformed_scenes(scene_good)) {
    const fs::path scene = campaign.input("scene.yaml");
    write(scene, text);
    campaign.add("explore", kind, quoted(scene) + " --out {out}/run", culprit.empty() ? scene.string() : culprit);
  }
  for (const auto& [text, kind] : malformed_urdfs()) {
    const fs::path urdf = campaign.input("hand.urdf");
    write(urdf, text);
    const fs::path scene = campaign.input("urdf-scene.yaml");
    write(scene, replaced(scene_good, kData.string() + "/robots/allegro.urdf", urdf.string()));
    campaign.add("explore", kind, quoted(scene) + " --out {out}/run", urdf.string());
  }

  // Sweeps.
  const fs::path good_scene = base / "scene.yaml";
  write(good_scene, scene_good);
  const std::string sweep_good = "scenes: [" + good_scene.string() + "]\ncontrollers: [active]\nseeds: [1, 2]\nduration_s: 0.05\n";
  const std::vector<std::tuple<std::string, std::string, std::string>> sweeps = {
      {replaced(sweep_good, "seeds: [1, 2]", "seeds: [1, -2]"), "bad value", "seeds"},
      {replaced(sweep_good, "seeds: [1, 2]", "seeds: [1, 1]"), "bad value", "listed twice"},
      {replaced(sweep_good, "controllers: [active]", "controllers: [passive]"), "bad value", "passive"},
      {replaced(sweep_good, "duration_s: 0.05", "duration_s: 0"), "bad value", "duration_s"},
      {replaced(sweep_good, "duration_s: 0.05", "duration_s: 1e12"), "bad value", "duration_s"},
      {replaced(sweep_good, "duration_s: 0.05", "duration_s: soon"), "wrong type", "duration_s"},
      {replaced(sweep_good, "duration_s: 0.05", "duration_s: 0.05\nduration_s: 1"), "duplicate key", "given twice"},
      {replaced(sweep_good, "duration_s: 0.05", "duration_s: 0.05\nmachines: 4"), "unknown key", "machines"},
      {replaced(sweep_good, good_scene.string(), "/nonexistent/scene.yaml"), "missing file", "/nonexistent/scene.yaml"},
      {replaced(sweep_good, "scenes: [" + good_scene.string() + "]\n", ""), "missing key", "scenes"},
      {replaced(sweep_good, "seeds: [1, 2]", "seeds: [1, 2"), "malformed YAML", ""},
      {"", "empty", ""},
  };
  for (const auto& [text, kind, culprit] : sweeps) {
    const fs::path sweep = campaign.input("sweep.yaml");
    write(sweep, text);
    campaign.add("sweep", kind, quoted(sweep) + " --out {out}/sweep", culprit.empty() ? sweep.string() : culprit);
  }

  // Run directories for report: one real run, then broken copies.
  const CliResult explored =
      run_palpate("explore " + quoted(good_scene) + " --duration 0.05 --no-occupancy --out " + quoted(base / "run"), base);
  ASSERT_EQ(explored.exit_code, 0) << explored.err;
  const std::string run_json = binary_file(base / "run" / "run.json");
  const std::string series = binary_file(base / "run" / "timeseries.csv");
  const std::vector<std::tuple<std::string, std::string, std::string>> runs = {
      {run_json.substr(0, run_json.size() / 2), series, "truncated"},
      {"", series, "empty"},
      {"[1, 2]", series, "wrong type"},
      {replaced(run_json, "\"controller\"", "\"kontroller\""), series, "missing key"},
      {run_json, series.substr(0, series.size() / 2) + "x,y\n", "not a number"},
      {run_json, "", "empty"},
      {run_json, "t,n\n0,1\n", "inconsistent header"},
  };
  for (const auto& [json, csv, kind] : runs) {
    const fs::path dir = campaign.input("run");
    write(dir / "run.json", json);
    write(dir / "timeseries.csv", csv);
    campaign.add("report", kind, quoted(dir) + " --out {out}/report.md --csv {out}/runs.csv", dir.string());
  }
  campaign.add("report", "missing file", "/nonexistent/run --out {out}/report.md", "/nonexistent/run");
  campaign.add("report", "not writable", quoted(base / "run") + " --out {out}/report.md --plots /proc/plots", "/proc/plots");
  campaign.add("report", "directory", quoted(base / "run") + " --csv {out}/runs.csv --out " + quoted(base), "is a directory");

  // Run directories for view: the real run with one of its files broken.
  const std::string trajectory = binary_file(base / "run" / "trajectory.csv");
  const std::vector<std::tuple<std::string, std::string, std::string>> view_files = {
      {"run.json", run_json.substr(0, run_json.size() / 2), "truncated"},
      {"trajectory.csv", trajectory.substr(0, trajectory.size() / 2) + "x\n", "not a number"},
      {"trajectory.csv", "t,body,x,y,z,qx,qy,qz,qw\n0,nobody,0,0,0,0,0,0,1\n", "inconsistent"},
      {"links.json", "{\"links\": [{\"name\": \"palm\"}]}", "missing key"},
      {"links.json", "{\"links\": [", "malformed JSON"},
      {"tactile.ply", "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nend_header\n1\n", "truncated"},
      {"occupancy.bt", "not an octree\n", "wrong format"},
  };
  for (const auto& [file, text, kind] : view_files) {
    const fs::path dir = campaign.input("viewrun");
    fs::create_directories(dir);
    for (const auto& entry : fs::directory_iterator(base / "run")) fs::copy_file(entry.path(), dir / entry.path().filename());
    write(dir / file, text);
    campaign.add("view", kind, quoted(dir) + " --out {out}/view.html", (dir / file).string());
  }
  campaign.add("view", "missing file", "/nonexistent/run --out {out}/view.html", "/nonexistent/run");
  campaign.add("view", "missing file", quoted(base / "run") + " --mesh /nonexistent/mesh.ply --out {out}/view.html",
               "/nonexistent/mesh.ply");

  // Options: values out of range, not numbers, non-finite, and counts that
  // would not fit in memory.
  const std::string cloud = quoted(good_cloud);
  const std::string gt = "--gt " + quoted(cup_yaml) + " --cloud " + cloud;
  const std::string scene = quoted(good_scene);
  const std::vector<std::tuple<std::string, std::string, std::string, std::string>> options = {
      {"evaluate", gt + " --samples 1000000000000 --out {out}/m.json", "--samples", "memory bound"},
      {"evaluate", gt + " --samples 0 --out {out}/m.json", "--samples", "bad value"},
      {"evaluate", gt + " --samples many --out {out}/m.json", "--samples", "not a number"},
      {"evaluate", gt + " --delta nan --out {out}/m.json", "--delta", "non-finite"},
      {"evaluate", gt + " --delta -1 --out {out}/m.json", "--delta", "bad value"},
      {"evaluate", gt + " --delta 1e400 --out {out}/m.json", "--delta", "not a number"},
      {"evaluate", gt + " --seed -1 --out {out}/m.json", "--seed", "bad value"},
      {"evaluate", gt + " --region nowhere --out {out}/m.json", "nowhere", "bad value"},
      {"evaluate", gt + " --out ''", "''", "bad output"},
      {"evaluate", gt + " --out /nonexistent/m.json", "/nonexistent", "bad output"},
      {"explore", scene + " --duration 1e9 --out {out}/run", "--duration", "memory bound"},
      {"explore", scene + " --duration 0 --out {out}/run", "--duration", "bad value"},
      {"explore", scene + " --duration inf --out {out}/run", "--duration", "non-finite"},
      {"explore", scene + " --seed -1 --out {out}/run", "--seed", "bad value"},
      {"explore", scene + " --seed 1.5 --out {out}/run", "--seed", "not a number"},
      {"explore", scene + " --controller passive --out {out}/run", "passive", "bad value"},
      {"explore", scene + " --occupancy-resolution 0 --out {out}/run", "--occupancy-resolution", "bad value"},
      {"explore", scene + " --out ''", "''", "bad output"},
      {"explore", scene + " --out /proc/run", "/proc/run", "bad output"},
      {"explore", scene + " --out " + quoted(base / "run"), "already exists", "bad output"},
      {"reconstruct", cloud + " --method poisson --out {out}/mesh.vtk", "mesh.vtk", "bad output"},
      {"reconstruct", cloud + " --method sculpt --out {out}/mesh.ply", "sculpt", "bad value"},
      {"reconstruct", cloud + " --method poisson --voxel -1 --out {out}/mesh.ply", "--voxel", "bad value"},
      {"reconstruct", cloud + " --method gp3 --gp3-neighbours 1 --out {out}/mesh.ply", "--gp3-neighbours", "bad value"},
      {"reconstruct", cloud + " --method poisson --out " + quoted(base), "is a directory", "bad output"},
      {"bump", cloud + " --min-rise -1 --out {out}/b.json", "--min-rise", "bad value"},
      {"bump", cloud + " --min-rise nan --out {out}/b.json", "--min-rise", "non-finite"},
      {"bump", cloud + " --ransac-iterations 0 --out {out}/b.json", "--ransac-iterations", "bad value"},
      {"bump", cloud + " --time-step 0 --out {out}/b.json", "--time-step", "bad value"},
      {"bump", cloud + " --out /nonexistent/b.json", "/nonexistent", "bad output"},
      {"sweep", quoted(base) + "/none.yaml --out {out}/s", "none.yaml", "missing file"},
      {"sweep", quoted(good_scene) + " --jobs 0 --out {out}/s", "--jobs", "bad value"},
      {"objects", "--only cup1 --out /proc/objects --examples {out}/examples", "/proc/objects", "bad output"},
  };
  for (const auto& [command, arguments, culprit, kind] : options) campaign.add(command, kind, arguments, culprit);

  ASSERT_GE(campaign.size(), 300U);
  campaign.run_all();
}

}  // namespace
}  // namespace palpate::testing
