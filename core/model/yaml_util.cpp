#include "core/model/yaml_util.h"

#include <filesystem>

namespace glissade::model {

YamlReader::YamlReader(std::string path) : path_(std::move(path)) {
  if (!std::filesystem::is_regular_file(path_)) throw LoadError(path_ + ": file not found");
  try {
    root_ = YAML::LoadFile(path_);
  } catch (const YAML::Exception& e) {
    throw LoadError(path_ + ":" + std::to_string(e.mark.line + 1) + ":" +
                    std::to_string(e.mark.column + 1) + ": YAML syntax error: " + e.msg);
  }
  if (!root_.IsMap()) throw LoadError(path_ + ": expected a YAML map at the top level");
}

void YamlReader::fail(const YAML::Node& node, const std::string& key,
                      const std::string& expected) const {
  std::string where = path_;
  if (node.IsDefined() && node.Mark().line >= 0)
    where += ":" + std::to_string(node.Mark().line + 1);
  throw LoadError(where + ": '" + key + "': expected " + expected);
}

YAML::Node YamlReader::optional(const YAML::Node& node, const std::string& key) const {
  if (!node.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  YAML::Node child = node[key];
  if (!child.IsDefined() || child.IsNull()) return YAML::Node(YAML::NodeType::Undefined);
  return child;
}

YAML::Node YamlReader::required(const YAML::Node& node, const std::string& key) const {
  YAML::Node child = optional(node, key);
  if (!child.IsDefined()) fail(node, key, "a value (the key is missing)");
  return child;
}

std::string YamlReader::string(const YAML::Node& node, const std::string& key) const {
  YAML::Node n = required(node, key);
  if (!n.IsScalar()) fail(n, key, "a string");
  return n.as<std::string>();
}

double YamlReader::number(const YAML::Node& node, const std::string& key) const {
  YAML::Node n = required(node, key);
  try {
    if (n.IsScalar()) return n.as<double>();
  } catch (const YAML::Exception&) {
  }
  fail(n, key,
       "a number, got '" + (n.IsScalar() ? n.Scalar() : std::string("a list or map")) + "'");
}

Eigen::VectorXd YamlReader::vector(const YAML::Node& node, const std::string& key, int n) const {
  YAML::Node seq = required(node, key);
  if (!seq.IsSequence() || static_cast<int>(seq.size()) != n)
    fail(seq, key, "a list of " + std::to_string(n) + " numbers");
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) {
    try {
      v[i] = seq[i].as<double>();
    } catch (const YAML::Exception&) {
      fail(seq[i], key, "a list of " + std::to_string(n) + " numbers");
    }
  }
  return v;
}

void YamlReader::onlyKeys(const YAML::Node& node, const std::string& where,
                          std::initializer_list<const char*> keys) const {
  if (!node.IsMap()) fail(node, where, "a map");
  for (const auto& kv : node) {
    const std::string k = kv.first.as<std::string>();
    bool ok = false;
    std::string list;
    for (const char* allowed : keys) {
      ok = ok || k == allowed;
      list += (list.empty() ? "" : ", ") + std::string(allowed);
    }
    if (!ok) fail(kv.first, where.empty() ? k : where + "." + k, "one of the keys " + list);
  }
}

}  // namespace glissade::model
