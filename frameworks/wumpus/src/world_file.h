// world_file.h: reads a world file (`size N`, `wumpus X Y`, `gold X Y`, then `pit X Y`...).
#ifndef WUMPUS_WORLD_FILE_H
#define WUMPUS_WORLD_FILE_H

#include <istream>
#include <string>

#include "WorldState.h"

namespace wumpus {

/// The largest world size accepted from a file or from -size (larger boards cannot be printed
/// or played in reasonable time).
inline constexpr int kMaxWorldSize = 1000;

/// Parses world-file text into `layout`. On failure returns false and sets `error` to the
/// original simulator's message, e.g. "Bad wumpus location in world file".
bool ParseWorld(std::istream& in, WorldState* layout, std::string* error);

/// Opens and parses `path`; "Unable to open world file PATH" if it cannot be opened.
bool ReadWorldFile(const std::string& path, WorldState* layout, std::string* error);

}  // namespace wumpus

#endif  // WUMPUS_WORLD_FILE_H
