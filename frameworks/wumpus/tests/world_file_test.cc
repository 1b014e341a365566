// world_file_test.cc: the world-file format and the original's error messages.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "world_file.h"

namespace {

std::string ParseError(const std::string& text) {
  std::istringstream in(text);
  WorldState layout;
  std::string error;
  EXPECT_FALSE(wumpus::ParseWorld(in, &layout, &error)) << text;
  return error;
}

TEST(WumpusWorldFile, ReadsTheSampleWorldInFileOrder) {
  std::istringstream in("size 4\nwumpus 1 3\ngold 2 3\npit 3 1\npit 3 3\npit 4 4\n");
  WorldState layout;
  std::string error;
  ASSERT_TRUE(wumpus::ParseWorld(in, &layout, &error)) << error;
  EXPECT_EQ(layout.worldSize, 4);
  EXPECT_EQ(layout.wumpusLocation, Location(1, 3));
  EXPECT_EQ(layout.goldLocation, Location(2, 3));
  ASSERT_EQ(layout.pitLocations.size(), 3u);
  EXPECT_EQ(layout.pitLocations[0], Location(3, 1));
  EXPECT_EQ(layout.pitLocations[2], Location(4, 4));
}

TEST(WumpusWorldFile, LayoutIsFreeWhitespaceAndPitsAreOptional) {
  std::istringstream in("  size 3 wumpus\t3 3\n\n gold 2 1");
  WorldState layout;
  std::string error;
  ASSERT_TRUE(wumpus::ParseWorld(in, &layout, &error)) << error;
  EXPECT_EQ(layout.worldSize, 3);
  EXPECT_TRUE(layout.pitLocations.empty());
}

TEST(WumpusWorldFile, SizeBelowTwoIsClampedToTwo) {
  std::istringstream in("size 1\nwumpus 2 2\ngold 1 2\n");
  WorldState layout;
  std::string error;
  ASSERT_TRUE(wumpus::ParseWorld(in, &layout, &error)) << error;
  EXPECT_EQ(layout.worldSize, 2);
}

TEST(WumpusWorldFile, WrongTokensNameTheToken) {
  EXPECT_EQ(ParseError("siz 4\nwumpus 1 3\ngold 2 3\n"), "Incorrect token in world file: siz");
  EXPECT_EQ(ParseError("size 4\ngold 2 3\n"), "Incorrect token in world file: gold");
  EXPECT_EQ(ParseError("size 4\nwumpus 1 3\ngold 2 3\npit 3 1\nbogus 3 3\npit 4 4\n"),
            "Incorrect token in world file: bogus");
}

TEST(WumpusWorldFile, TruncatedFileRepeatsTheLastToken) {
  EXPECT_EQ(ParseError("size 4\nwumpus 1 3\n"), "Incorrect token in world file: wumpus");
  EXPECT_EQ(ParseError(""), "Incorrect token in world file: ");
}

TEST(WumpusWorldFile, LocationsOutsideTheWorldOrAtHomeAreBad) {
  EXPECT_EQ(ParseError("size 4\nwumpus 9 9\ngold 2 3\n"), "Bad wumpus location in world file");
  EXPECT_EQ(ParseError("size 4\nwumpus 1 1\ngold 2 3\n"), "Bad wumpus location in world file");
  EXPECT_EQ(ParseError("size 4\nwumpus 1 3\ngold 0 3\n"), "Bad gold location in world file");
  EXPECT_EQ(ParseError("size 4\nwumpus 1 3\ngold 2 3\npit 1 1\n"),
            "Bad pit location in world file");
  EXPECT_EQ(ParseError("size 4\nwumpus 1 3\ngold 2 3\npit 5 1\n"),
            "Bad pit location in world file");
}

TEST(WumpusWorldFile, MissingOrNonNumericCoordinatesAreBadLocations) {
  EXPECT_EQ(ParseError("size 4\nwumpus x 3\ngold 2 3\n"), "Bad wumpus location in world file");
  EXPECT_EQ(ParseError("size 4\nwumpus 1 3\ngold 2 3\npit 3\n"),
            "Bad pit location in world file");
}

TEST(WumpusWorldFile, HugeSizeIsRefused) {
  EXPECT_EQ(ParseError("size 5000\nwumpus 1 3\ngold 2 3\n"),
            "World size in world file is too large: 5000 (at most 1000)");
}

TEST(WumpusWorldFile, MissingFileIsReported) {
  WorldState layout;
  std::string error;
  EXPECT_FALSE(wumpus::ReadWorldFile("no/such/world.txt", &layout, &error));
  EXPECT_EQ(error, "Unable to open world file no/such/world.txt");
}

TEST(WumpusWorldFile, ReadsTheRecordedTestWorld) {
  WorldState layout;
  std::string error;
  ASSERT_TRUE(wumpus::ReadWorldFile(WUMPUS_RECORDED "/testworld.txt", &layout, &error)) << error;
  EXPECT_EQ(layout.pitLocations.size(), 3u);
}

}  // namespace
