// world_file.cc: the world-file reader, with the original simulator's tokens and messages.
#include "world_file.h"

#include <fstream>

namespace wumpus {
namespace {

// Whitespace-separated tokens as `stream >> word` reads them. As in the original, a failed
// read leaves the previous token in place, so a file that stops after `wumpus 1 3` reports
// "Incorrect token in world file: wumpus"; a failed number reads as 0.
class TokenReader {
 public:
  explicit TokenReader(std::istream& in) : in_(in) {}
  bool Word() { return static_cast<bool>(in_ >> word_); }
  const std::string& word() const { return word_; }
  int Number() {
    int value = 0;
    if (!(in_ >> value)) value = 0;
    return value;
  }

 private:
  std::istream& in_;
  std::string word_;
};

bool ExpectWord(TokenReader& reader, const char* expected, std::string* error) {
  reader.Word();
  if (reader.word() == expected) return true;
  *error = "Incorrect token in world file: " + reader.word();
  return false;
}

// Reads "X Y" and checks it names a square of the world other than (1,1).
bool ReadSquare(TokenReader& reader, int size, const char* what, Location* square,
                std::string* error) {
  const int x = reader.Number();
  const int y = reader.Number();
  if (x < 1 || x > size || y < 1 || y > size || (x == 1 && y == 1)) {
    *error = std::string("Bad ") + what + " location in world file";
    return false;
  }
  *square = Location(x, y);
  return true;
}

}  // namespace

bool ParseWorld(std::istream& in, WorldState* layout, std::string* error) {
  TokenReader reader(in);
  WorldState result;
  if (!ExpectWord(reader, "size", error)) return false;
  result.worldSize = reader.Number();
  if (result.worldSize < 2) result.worldSize = 2;
  if (result.worldSize > kMaxWorldSize) {
    *error = "World size in world file is too large: " + std::to_string(result.worldSize) +
             " (at most " + std::to_string(kMaxWorldSize) + ")";
    return false;
  }
  if (!ExpectWord(reader, "wumpus", error)) return false;
  if (!ReadSquare(reader, result.worldSize, "wumpus", &result.wumpusLocation, error)) {
    return false;
  }
  if (!ExpectWord(reader, "gold", error)) return false;
  if (!ReadSquare(reader, result.worldSize, "gold", &result.goldLocation, error)) return false;
  while (reader.Word()) {
    if (reader.word() != "pit") {
      *error = "Incorrect token in world file: " + reader.word();
      return false;
    }
    Location pit;
    if (!ReadSquare(reader, result.worldSize, "pit", &pit, error)) return false;
    result.pitLocations.push_back(pit);
  }
  *layout = result;
  return true;
}

bool ReadWorldFile(const std::string& path, WorldState* layout, std::string* error) {
  std::ifstream in(path);
  if (!in.is_open()) {
    *error = "Unable to open world file " + path;
    return false;
  }
  return ParseWorld(in, layout, error);
}

}  // namespace wumpus
