#pragma once
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <string>

#include "core/model/errors.h"

namespace glissade::model {

/// Reads YAML values with errors that name the file, the line and the key.
class YamlReader {
 public:
  /// Parses the file; a syntax error throws LoadError "FILE:LINE:COL: ...".
  explicit YamlReader(std::string path);
  const YAML::Node& root() const { return root_; }
  const std::string& path() const { return path_; }

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key,
                         const std::string& expected) const;
  /// node[key] if present (and not null), else an undefined node.
  YAML::Node optional(const YAML::Node& node, const std::string& key) const;
  /// node[key], failing when missing.
  YAML::Node required(const YAML::Node& node, const std::string& key) const;
  std::string string(const YAML::Node& node, const std::string& key) const;
  /// true or false (YAML's spellings of them), failing otherwise.
  bool boolean(const YAML::Node& node, const std::string& key) const;
  /// A scalar node's text (a map key, a list item), failing on a list or map.
  std::string scalar(const YAML::Node& node, const std::string& where) const;
  /// A finite number: NaN and infinities fail, naming the key.
  double number(const YAML::Node& node, const std::string& key) const;
  /// A finite number in [lo, hi]; `expected` says what it is ("a duration in seconds").
  double number(const YAML::Node& node, const std::string& key, double lo, double hi,
                const std::string& expected) const;
  /// A sequence of exactly n finite numbers.
  Eigen::VectorXd vector(const YAML::Node& node, const std::string& key, int n) const;
  /// Same, each in [lo, hi].
  Eigen::VectorXd vector(const YAML::Node& node, const std::string& key, int n, double lo,
                         double hi, const std::string& expected) const;
  /// Checks that a map has only the given keys (catches typos).
  void onlyKeys(const YAML::Node& node, const std::string& where,
                std::initializer_list<const char*> keys) const;

 private:
  std::string path_;
  YAML::Node root_;
};

}  // namespace glissade::model
