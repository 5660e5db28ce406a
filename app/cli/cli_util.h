#pragma once
#include <nlohmann/json.hpp>
#include <string>

namespace glissade::cli {

/// Writes text to path through a temporary file and a rename, so a reader never sees half.
void writeFileAtomic(const std::string& path, const std::string& text);

/// Prints JSON (indented) to stdout.
void printJson(const nlohmann::json& j);

/// Seconds since an arbitrary origin (steady clock).
double now();

}  // namespace glissade::cli
