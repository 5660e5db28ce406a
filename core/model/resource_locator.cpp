#include "core/model/resource_locator.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/model/errors.h"

namespace fs = std::filesystem;

namespace glissade::model {

namespace {

bool packageXmlNames(const fs::path& file, const std::string& pkg) {
  std::ifstream in(file);
  if (!in) return false;
  std::stringstream text;
  text << in.rdbuf();
  return text.str().find("<name>" + pkg + "</name>") != std::string::npos;
}

}  // namespace

ResourceLocator::ResourceLocator(std::string base_dir, std::map<std::string, std::string> packages)
    : base_dir_(std::move(base_dir)), packages_(std::move(packages)) {
  if (const char* env = std::getenv("ROS_PACKAGE_PATH")) {
    std::stringstream ss(env);
    std::string item;
    while (std::getline(ss, item, ':'))
      if (!item.empty()) ros_paths_.push_back(item);
  }
}

std::string ResourceLocator::resolve(const std::string& uri) const {
  const std::string pkg_prefix = "package://";
  const std::string file_prefix = "file://";
  if (uri.rfind(file_prefix, 0) == 0) {
    const std::string path = uri.substr(file_prefix.size());
    if (std::error_code ec; !fs::exists(path, ec))
      throw LoadError("'" + uri + "': file " + path + " does not exist");
    return path;
  }
  if (uri.rfind(pkg_prefix, 0) == 0) {
    const std::string rest = uri.substr(pkg_prefix.size());
    const auto slash = rest.find('/');
    const std::string pkg = rest.substr(0, slash);
    const std::string rel = slash == std::string::npos ? "" : rest.substr(slash + 1);
    std::vector<std::string> roots;
    if (auto it = packages_.find(pkg); it != packages_.end()) roots.push_back(it->second);
    for (const auto& p : ros_paths_) {
      roots.push_back((fs::path(p) / pkg).string());
      if (fs::path(p).filename() == pkg) roots.push_back(p);
    }
    // A package as published: the file sits somewhere inside it (urdf/, robots/), and the
    // package's root is the folder of that name or whose package.xml names it.
    std::error_code ec;
    for (fs::path a = fs::absolute(base_dir_, ec); !ec && !a.empty(); a = a.parent_path()) {
      if (a.filename() == pkg || packageXmlNames(a / "package.xml", pkg))
        roots.push_back(a.string());
      if (a == a.parent_path()) break;
    }
    std::vector<std::string> found;  // package folders that exist but lack the file
    for (const auto& root : roots) {
      const fs::path candidate = fs::path(root) / rel;
      if (std::error_code ec; fs::exists(candidate, ec))
        return candidate.lexically_normal().string();
      if (std::error_code ec; fs::is_directory(root, ec))
        found.push_back(candidate.lexically_normal().string());
    }
    if (!found.empty()) {
      std::string files;
      for (const auto& f : found) files += (files.empty() ? "" : ", ") + f;
      throw LoadError("'" + uri + "': package '" + pkg + "' has no file '" + rel + "' (expected " +
                      files + ")");
    }
    std::string searched;
    for (const auto& r : roots) searched += (searched.empty() ? "" : ", ") + r;
    throw LoadError("'" + uri + "': package '" + pkg + "' not found (searched: " +
                    (searched.empty() ? "no roots; give it under 'packages' in the profile or "
                                        "in ROS_PACKAGE_PATH"
                                      : searched) +
                    ")");
  }
  fs::path path(uri);
  if (path.is_relative()) path = fs::path(base_dir_) / path;
  if (std::error_code ec; !fs::exists(path, ec))
    throw LoadError("'" + uri + "': file " + path.lexically_normal().string() + " does not exist");
  return path.lexically_normal().string();
}

}  // namespace glissade::model
