// Numbers as the command line gives them: one item ("0.3"), or comma-separated items ("x,y,z",
// "fx,fy,cx,cy"). One reader for poses, workspaces, intrinsics, planes and joint values.
#pragma once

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

}  // namespace gengrasp
