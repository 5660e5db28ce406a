#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "core/io/atomic_file.h"

namespace glissade::cli {

using io::writeFileAtomic;

/// Prints JSON (indented) to stdout.
void printJson(const nlohmann::json& j);

/// Seconds since an arbitrary origin (steady clock).
double now();

}  // namespace glissade::cli
