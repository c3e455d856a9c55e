#pragma once
// Small helpers for the examples' command lines.
#include <sstream>
#include <string>
#include <vector>

namespace examples {

// "16,24,32" → {"16", "24", "32"}: the lists of a study's command line.
inline std::vector<std::string> split(const std::string& list) {
  std::vector<std::string> items;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) items.push_back(item);
  return items;
}

}  // namespace examples
