#pragma once
// Comma-separated numbers of an option ("1640,480", "44,92", "x,y,w,h"): every item must be
// a whole number of type T, else InputError(problem) — the option's own one-line message.
#include <string>
#include <sstream>
#include <type_traits>
#include <vector>

#include "vigil/core/error.h"

namespace vigil::cli {

template <typename T>
std::vector<T> parseNumberList(const std::string& text, const std::string& problem) {
  static_assert(std::is_same_v<T, int> || std::is_same_v<T, double>, "int or double");
  std::vector<T> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    try {
      if constexpr (std::is_same_v<T, int>) out.push_back(std::stoi(item, &used));
      else out.push_back(std::stod(item, &used));
    } catch (const std::exception&) {
      throw InputError(problem);
    }
    checkInput(used == item.size(), problem);
  }
  return out;
}

}  // namespace vigil::cli
