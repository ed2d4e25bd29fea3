#include "core/hand/urdf_checks.h"

#include <tinyxml.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <set>
#include <sstream>

#include "core/common/error.h"

namespace gengrasp::urdf_detail {
namespace {

// Numeric attributes by element tag, as the URDF specification defines them.
const std::map<std::string, std::vector<std::string>>& numeric_attributes() {
  static const std::map<std::string, std::vector<std::string>> table = {
      {"origin", {"xyz", "rpy"}},
      {"axis", {"xyz"}},
      {"limit", {"lower", "upper", "effort", "velocity"}},
      {"box", {"size"}},
      {"cylinder", {"radius", "length"}},
      {"sphere", {"radius"}},
      {"mesh", {"scale"}},
      {"mass", {"value"}},
      {"inertia", {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}},
      {"mimic", {"multiplier", "offset"}},
  };
  return table;
}

// Each whitespace-separated token of `value` must be a finite number.
void check_numbers(const std::string& path, const std::string& where, const std::string& attr,
                   const std::string& value) {
  std::istringstream in(value);
  std::string token;
  while (in >> token) {
    errno = 0;
    char* end = nullptr;
    const double d = std::strtod(token.c_str(), &end);
    const bool parsed = end && *end == '\0' && end != token.c_str();
    if (!parsed || !std::isfinite(d) || (errno == ERANGE && std::abs(d) > 1.0))
      throw InputError(path, where + " " + attr + "=\"" + value + "\": '" + token +
                                 "' is not a finite number");
  }
}

// Walks the children of a <link> or <joint>, checking numeric attributes.
void check_element(const std::string& path, const std::string& owner, const TiXmlElement* e,
                   const std::string& context) {
  for (const TiXmlElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string tag = c->ValueStr();
    const std::string here = context + "<" + tag + ">";
    const auto it = numeric_attributes().find(tag);
    if (it != numeric_attributes().end()) {
      for (const std::string& attr : it->second) {
        const char* value = c->Attribute(attr.c_str());
        if (value)
          check_numbers(path, owner + " " + here + " (line " + std::to_string(c->Row()) + ")",
                        attr, value);
      }
    }
    check_element(path, owner, c, here + " ");
  }
}

struct JointLinks {
  std::string name, parent, child;
};

std::string in_quotes(const std::string& s) { return "'" + s + "'"; }

// The joints must make a forest: one parent per link, no closed chains.
void check_tree(const std::string& path, const std::vector<JointLinks>& joints) {
  std::map<std::string, const JointLinks*> parent_of;
  for (const JointLinks& j : joints) {
    if (j.parent.empty() || j.child.empty()) continue;  // urdfdom reports these
    if (j.parent == j.child)
      throw InputError(path, "joint " + in_quotes(j.name) + ": link " + in_quotes(j.child) +
                                 " is its own parent (kinematic loop)");
    const auto [it, inserted] = parent_of.emplace(j.child, &j);
    if (!inserted)
      throw InputError(path, "joint " + in_quotes(j.name) + ": link " + in_quotes(j.child) +
                                 " already has parent joint " + in_quotes(it->second->name) +
                                 " (kinematic loop: a hand must be a tree)");
  }
  // Walk up from every link; meeting a link twice closes a chain. Links whose walk reached
  // a root are remembered, so each link is walked over about once.
  std::set<std::string> rooted;
  for (const auto& entry : parent_of) {
    std::set<std::string> seen;
    std::set<std::string> loop;
    std::string cur = entry.first;
    for (auto it = parent_of.find(cur); it != parent_of.end() && !rooted.count(cur);
         it = parent_of.find(cur)) {
      if (!seen.insert(cur).second) {
        // cur is on the cycle: collect its joints.
        std::string l = cur;
        do {
          const JointLinks* j = parent_of.at(l);
          loop.insert(in_quotes(j->name));
          l = j->parent;
        } while (l != cur);
        std::string names;
        for (const std::string& n : loop) names += (names.empty() ? "" : ", ") + n;
        throw InputError(path, "joints " + names + " form a kinematic loop");
      }
      cur = it->second->parent;
    }
    rooted.insert(seen.begin(), seen.end());
  }
}

std::string child_link(const TiXmlElement* joint, const char* tag) {
  const TiXmlElement* e = joint->FirstChildElement(tag);
  const char* link = e ? e->Attribute("link") : nullptr;
  return link ? link : "";
}

}  // namespace

XmlFacts check_urdf_xml(const std::string& path, const std::string& text) {
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  if (doc.Error())
    throw InputError(path, "malformed XML at line " + std::to_string(doc.ErrorRow()) +
                               ", column " + std::to_string(doc.ErrorCol()) + ": " +
                               doc.ErrorDesc());
  const TiXmlElement* robot = doc.RootElement();
  if (!robot || robot->ValueStr() != "robot") throw InputError(path, "no <robot> element");

  XmlFacts facts;
  std::vector<JointLinks> joints;
  static const std::set<std::string> supported = {"revolute", "continuous", "prismatic", "fixed"};
  static const std::set<std::string> unsupported = {"floating", "planar"};
  for (const TiXmlElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->ValueStr();
    if (tag != "link" && tag != "joint") continue;
    const std::string line = " (line " + std::to_string(e->Row()) + ")";
    const char* name = e->Attribute("name");
    if (!name || !*name) throw InputError(path, "<" + tag + ">" + line + " has no name");
    const std::string owner = tag + " '" + name + "'";
    if (tag == "joint") {
      facts.joint_order.push_back(name);
      joints.push_back({name, child_link(e, "parent"), child_link(e, "child")});
      const char* type = e->Attribute("type");
      if (!type) throw InputError(path, owner + line + ": no type");
      if (unsupported.count(type))
        throw InputError(path, owner + line + ": type '" + type +
                                   "' is not supported (a hand's joints are revolute, "
                                   "continuous, prismatic or fixed)");
      if (!supported.count(type))
        throw InputError(path, owner + line + ": unknown joint type '" + type +
                                   "' (expected revolute, continuous, prismatic or fixed)");
    }
    check_element(path, owner, e, "");
  }
  check_tree(path, joints);
  return facts;
}

}  // namespace gengrasp::urdf_detail
