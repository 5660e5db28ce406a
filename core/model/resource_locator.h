#pragma once
#include <map>
#include <string>
#include <vector>

namespace glissade::model {

/// Resolves package://, file:// and relative URIs to files on disk.
class ResourceLocator {
 public:
  /// base_dir: where relative URIs start; packages: package name -> root folder.
  /// Folders in ROS_PACKAGE_PATH are searched after the given packages.
  ResourceLocator(std::string base_dir, std::map<std::string, std::string> packages = {});

  /// The file a URI names. Throws LoadError naming the URI and the roots searched.
  std::string resolve(const std::string& uri) const;

 private:
  std::string base_dir_;
  std::map<std::string, std::string> packages_;
  std::vector<std::string> ros_paths_;
};

}  // namespace glissade::model
