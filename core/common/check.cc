#include "core/common/check.h"

#include <stdexcept>

namespace gengrasp::detail {

void check_failed(const char* condition, const std::string& message, const char* file, int line) {
  throw std::logic_error(std::string(file) + ":" + std::to_string(line) + ": check failed (" + condition + "): " + message);
}

void size_check_failed(long long size, long long expected, const char* what, const char* file, int line) {
  throw std::logic_error(std::string(file) + ":" + std::to_string(line) + ": " + what + " has size " +
                         std::to_string(size) + ", expected " + std::to_string(expected));
}

}  // namespace gengrasp::detail
