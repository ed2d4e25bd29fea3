#include "core/common/number_list.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/common/error.h"

namespace gengrasp {

std::string trim_blanks(const std::string& text) {
  const std::size_t first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

bool parse_finite(const std::string& text, double* value) {
  if (text.empty()) return false;
  char* stop = nullptr;
  errno = 0;
  const double x = std::strtod(text.c_str(), &stop);
  if (stop != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(x)) return false;
  *value = x;
  return true;
}

std::vector<double> parse_number_list(const std::string& text, const std::string& what) {
  std::vector<double> numbers;
  if (text.empty()) return numbers;
  for (std::size_t begin = 0;;) {
    const std::size_t comma = text.find(',', begin);
    const std::size_t end = comma == std::string::npos ? text.size() : comma;
    const std::string item = trim_blanks(text.substr(begin, end - begin));
    if (item.empty())
      throw InputError(what, "'" + text + "' has an empty item (a doubled, leading or trailing comma)");
    double x = 0.0;
    if (!parse_finite(item, &x)) throw InputError(what, "'" + item + "' is not a finite number (in '" + text + "')");
    numbers.push_back(x);
    if (comma == std::string::npos) return numbers;
    begin = comma + 1;
  }
}

void for_each_assignment(const std::string& text, const std::string& what,
                         const std::function<void(const std::string& name, const std::string& value)>& item) {
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ',')) {
    part = trim_blanks(part);
    if (part.empty()) continue;
    const std::size_t eq = part.find('=');
    if (eq == std::string::npos) throw InputError(what, "'" + part + "' is not NAME=VALUE");
    item(trim_blanks(part.substr(0, eq)), trim_blanks(part.substr(eq + 1)));
  }
}

}  // namespace gengrasp
