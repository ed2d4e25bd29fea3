// Template part of json_input.h.
#pragma once

#include <nlohmann/json.hpp>

#include "core/common/error.h"

namespace gengrasp {

template <class F>
auto interpret_json(const std::string& source, F&& interpret) -> decltype(interpret()) {
  try {
    return interpret();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, std::string("unexpected content: ") + e.what());
  }
}

}  // namespace gengrasp
