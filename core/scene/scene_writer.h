#pragma once
#include <string>

#include "core/scene/scene.h"

namespace glissade::scene {

/// The scene as YAML that loadScene reads back to the same scene. Paths written relative to the
/// scene's folder (robot profile, URDFs, meshes) are rewritten relative to `target`'s folder.
std::string sceneYaml(const Scene& s, const std::string& target);

/// Writes sceneYaml to path atomically (temporary file, then rename).
void saveScene(const Scene& s, const std::string& path);

}  // namespace glissade::scene
