#include "core/model/srdf.h"

#include <tinyxml2.h>

#include "core/model/errors.h"

namespace glissade::model {

Srdf loadSrdf(const std::string& path) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS)
    throw LoadError(path + ":" + std::to_string(doc.ErrorLineNum()) +
                    ": not valid XML: " + (doc.ErrorStr() ? doc.ErrorStr() : "unknown error"));
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw LoadError(path + ": expected a <robot> root element");
  auto attr = [&](const tinyxml2::XMLElement* e, const char* name) {
    const char* v = e->Attribute(name);
    if (!v)
      throw LoadError(path + ":" + std::to_string(e->GetLineNum()) + ": <" + e->Name() +
                      "> expects attribute '" + name + "'");
    return std::string(v);
  };
  Srdf srdf;
  for (auto* gs = robot->FirstChildElement("group_state"); gs;
       gs = gs->NextSiblingElement("group_state")) {
    auto& state = srdf.group_states[attr(gs, "name")];
    for (auto* j = gs->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
      const std::string name = attr(j, "name");
      double value = 0;
      if (j->QueryDoubleAttribute("value", &value) != tinyxml2::XML_SUCCESS)
        throw LoadError(path + ":" + std::to_string(j->GetLineNum()) + ": <joint name=\"" + name +
                        "\"> expects a numeric 'value'");
      state[name] = value;
    }
  }
  for (auto* dc = robot->FirstChildElement("disable_collisions"); dc;
       dc = dc->NextSiblingElement("disable_collisions"))
    srdf.disabled_collisions.emplace_back(attr(dc, "link1"), attr(dc, "link2"));
  return srdf;
}

}  // namespace glissade::model
