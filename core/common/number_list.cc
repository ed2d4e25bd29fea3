#include "core/common/number_list.h"

#include <cmath>
#include <cstdlib>

#include "core/common/error.h"

namespace gengrasp {

std::vector<double> parse_number_list(const std::string& text, const std::string& what) {
  std::vector<double> numbers;
  if (text.empty()) return numbers;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = text.find(',', begin);
    const std::size_t end = comma == std::string::npos ? text.size() : comma;
    const std::size_t first = text.find_first_not_of(" \t", begin);
    const std::size_t last = text.find_last_not_of(" \t", end == 0 ? 0 : end - 1);
    if (first == std::string::npos || first >= end || last == std::string::npos || last < first)
      throw InputError(what, "'" + text + "' has an empty item (a doubled, leading or trailing comma)");
    const std::string item = text.substr(first, last + 1 - first);
    char* stop = nullptr;
    const double x = std::strtod(item.c_str(), &stop);
    if (stop != item.c_str() + item.size() || !std::isfinite(x))
      throw InputError(what, "'" + item + "' is not a finite number (in '" + text + "')");
    numbers.push_back(x);
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return numbers;
}

}  // namespace gengrasp
