#include "core/model/yaml_util.h"

#include <cmath>
#include <filesystem>
#include <map>

#include "core/io/format.h"

namespace glissade::model {

using io::fmt;

namespace {

// yaml-cpp keeps the first of two equal keys in a map and drops the second without a word: a
// scene with two `walk:` maps would silently lose one.
void rejectDuplicateKeys(const std::string& path, const YAML::Node& node) {
  if (node.IsSequence())
    for (const YAML::Node& child : node) rejectDuplicateKeys(path, child);
  if (!node.IsMap()) return;
  std::map<std::string, int> first_line;
  for (const auto& kv : node) {
    if (kv.first.IsScalar()) {
      const int line = kv.first.Mark().line + 1;
      const auto [it, fresh] = first_line.emplace(kv.first.Scalar(), line);
      if (!fresh)
        throw LoadError(path + ":" + std::to_string(line) + ": '" + kv.first.Scalar() +
                        "': expected each key once in a map (it is also at line " +
                        std::to_string(it->second) + ")");
    }
    rejectDuplicateKeys(path, kv.second);
  }
}

}  // namespace

YamlReader::YamlReader(std::string path) : path_(std::move(path)) {
  if (std::error_code ec; !std::filesystem::is_regular_file(path_, ec))
    throw LoadError(path_ + ": file not found");
  try {
    root_ = YAML::LoadFile(path_);
  } catch (const YAML::Exception& e) {
    throw LoadError(path_ + ":" + std::to_string(e.mark.line + 1) + ":" +
                    std::to_string(e.mark.column + 1) + ": YAML syntax error: " + e.msg);
  }
  if (!root_.IsMap()) throw LoadError(path_ + ": expected a YAML map at the top level");
  rejectDuplicateKeys(path_, root_);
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

bool YamlReader::boolean(const YAML::Node& node, const std::string& key) const {
  YAML::Node n = required(node, key);
  bool b = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, b)) fail(n, key, "true or false");
  return b;
}

std::string YamlReader::scalar(const YAML::Node& node, const std::string& where) const {
  if (!node.IsScalar()) fail(node, where, "a name, not a list or map");
  return node.Scalar();
}

namespace {

// yaml-cpp reads ".nan" and ".inf" as numbers: no length, angle or duration is either.
bool finiteNumber(const YAML::Node& n, double& v) {
  try {
    if (!n.IsScalar()) return false;
    v = n.as<double>();
    return std::isfinite(v);
  } catch (const YAML::Exception&) {
    return false;
  }
}

std::string shown(const YAML::Node& n) {
  return n.IsScalar() ? "'" + n.Scalar() + "'" : std::string("a list or map");
}

}  // namespace

double YamlReader::number(const YAML::Node& node, const std::string& key) const {
  YAML::Node n = required(node, key);
  double v = 0;
  if (!finiteNumber(n, v)) fail(n, key, "a finite number, got " + shown(n));
  return v;
}

double YamlReader::number(const YAML::Node& node, const std::string& key, double lo, double hi,
                          const std::string& expected) const {
  const double v = number(node, key);
  if (!(v >= lo && v <= hi)) fail(required(node, key), key, expected + ", got " + fmt(v, 6));
  return v;
}

Eigen::VectorXd YamlReader::vector(const YAML::Node& node, const std::string& key, int n) const {
  YAML::Node seq = required(node, key);
  const std::string what = "a list of " + std::to_string(n) + " finite numbers";
  if (!seq.IsSequence() || static_cast<int>(seq.size()) != n) fail(seq, key, what);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i)
    if (!finiteNumber(seq[i], v[i])) fail(seq[i], key, what + ", got " + shown(seq[i]));
  return v;
}

Eigen::VectorXd YamlReader::vector(const YAML::Node& node, const std::string& key, int n, double lo,
                                   double hi, const std::string& expected) const {
  const Eigen::VectorXd v = vector(node, key, n);
  for (int i = 0; i < n; ++i)
    if (!(v[i] >= lo && v[i] <= hi))
      fail(required(node, key), key, expected + ", got " + fmt(v[i], 6));
  return v;
}

void YamlReader::onlyKeys(const YAML::Node& node, const std::string& where,
                          std::initializer_list<const char*> keys) const {
  if (!node.IsMap()) fail(node, where, "a map");
  for (const auto& kv : node) {
    const std::string k = scalar(kv.first, where.empty() ? "key" : where + " key");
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
