// Comma-separated numbers as the command line gives them ("x,y,z", "fx,fy,cx,cy"): one reader
// for poses, workspaces, intrinsics and planes.
#pragma once

#include <string>
#include <vector>

namespace gengrasp {

// The numbers of `text`, in order; spaces or tabs around an item are allowed. Throws InputError
// naming `what` (the option or file) for an empty item (a doubled, leading or trailing comma) or
// an item that is not a finite number. An empty text gives no numbers.
std::vector<double> parse_number_list(const std::string& text, const std::string& what);

}  // namespace gengrasp
