// Loads the recorded real-server messages (one per line) that the tests use as fixtures.
#pragma once

#include <fstream>
#include <string>
#include <vector>

namespace kse::simspark::testing {

inline std::vector<std::string> LoadRecorded(const std::string& name) {
  std::ifstream in(std::string(KSE_SIMSPARK_RECORDED) + "/" + name);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace kse::simspark::testing
