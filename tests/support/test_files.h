#pragma once
// Reading a whole file in a test (bytes as they are, "" when it cannot be
// read: the assertion that follows then fails on the content).
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace bifa::test {

inline std::string readBytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace bifa::test
