#include "palpate/core/yaml_keys.hpp"

#include <yaml-cpp/yaml.h>

#include <map>

#include "palpate/core/input_error.hpp"

namespace palpate::core {
namespace {

void check_node(const YAML::Node& node, const std::filesystem::path& file, int depth) {
  // yaml-cpp's parser limits nesting itself; this bound keeps an alias
  // structure from walking without end.
  if (depth > 256) return;
  if (node.IsMap()) {
    std::map<std::string, int> first_line;
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (it->first.IsScalar()) {
        const int line = it->first.Mark().line + 1;
        const auto [seen, inserted] = first_line.emplace(it->first.Scalar(), line);
        if (!inserted)
          throw InputError(file, line, "key '" + it->first.Scalar() + "' is given twice (first on line " +
                                           std::to_string(seen->second) + ")");
      }
      check_node(it->second, file, depth + 1);
    }
  } else if (node.IsSequence()) {
    for (const YAML::Node& item : node) check_node(item, file, depth + 1);
  }
}

}  // namespace

void check_unique_yaml_keys(const std::string& text, const std::filesystem::path& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception&) {
    return;
  }
  check_node(root, file, 0);
}

}  // namespace palpate::core
