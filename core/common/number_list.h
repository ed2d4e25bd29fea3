// Numbers as the command line gives them: one item ("0.3"), or comma-separated items ("x,y,z",
// "fx,fy,cx,cy"). One reader for poses, workspaces, intrinsics, planes and joint values.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace gengrasp {

// `text` without the spaces and tabs around it.
std::string trim_blanks(const std::string& text);

// The finite number `text` spells, all of it (strtod's syntax; no blank after it): false for
// anything else, a value out of double's range included (as std::stod refuses it).
bool parse_finite(const std::string& text, double* value);

// The numbers of `text`, in order; spaces or tabs around an item are allowed. Throws InputError
// naming `what` (the option or file) for an empty item (a doubled, leading or trailing comma) or
// an item that is not a finite number. An empty text gives no numbers.
std::vector<double> parse_number_list(const std::string& text, const std::string& what);

// Calls `item(name, value)` for each "NAME=VALUE" of the comma-separated `text` (the --joints
// lists), in order, both trimmed of blanks; blank items are skipped. Throws InputError naming
// `what` for an item without '=' when it comes to it, so the items before it are seen first.
void for_each_assignment(const std::string& text, const std::string& what,
                         const std::function<void(const std::string& name, const std::string& value)>& item);

}  // namespace gengrasp
