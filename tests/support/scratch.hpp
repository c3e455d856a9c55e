#pragma once
// Files the tests write and read back: `name` in the folder `folder` of the system's temporary
// directory, created on use.
#include <filesystem>
#include <string>

namespace test_support {

inline std::filesystem::path scratch(const std::string& folder, const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / folder;
  std::filesystem::create_directories(dir);
  return dir / name;
}

}  // namespace test_support
