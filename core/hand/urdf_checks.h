// Internal to core/hand: checks of a URDF's XML before urdfdom reads it, so that malformed
// XML, unknown joint types and non-finite numbers get messages naming line and element.
// Not part of the public interface (nothing outside core/hand includes it).
#pragma once

#include <string>
#include <vector>

namespace gengrasp::urdf_detail {

struct XmlFacts {
  std::vector<std::string> joint_order;  // joint names in document order
};

// Throws InputError(path, ...) on malformed XML, a missing <robot>, a link or joint without
// a name, a joint without a type or with an unknown or unsupported one, any number that is
// unreadable or not finite in the attributes URDF defines as numbers, and joints that do not
// form a tree (a link that is its own parent, has two parents, or closes a chain).
XmlFacts check_urdf_xml(const std::string& path, const std::string& text);

}  // namespace gengrasp::urdf_detail
