// Tests of UnifiedDiff: hunks, counts and context, as `kse fmt --check` prints them.
#include "format/line_diff.h"

#include <gtest/gtest.h>

namespace kse {
namespace {

TEST(UnifiedDiff, EqualTextsGiveNothing) { EXPECT_EQ(UnifiedDiff("a\nb\n", "a\nb\n", "x", "y"), ""); }

TEST(UnifiedDiff, OneChangedLineWithContext) {
  EXPECT_EQ(UnifiedDiff("1\n2\n3\n4\n5\n6\n", "1\n2\n3\nfour\n5\n6\n", "old", "new", 2),
            "--- old\n+++ new\n@@ -2,5 +2,5 @@\n 2\n 3\n-4\n+four\n 5\n 6\n");
}

TEST(UnifiedDiff, DistantChangesGiveTwoHunks) {
  EXPECT_EQ(UnifiedDiff("a\n1\n2\n3\n4\n5\n6\nb\n", "A\n1\n2\n3\n4\n5\n6\nB\n", "o", "n", 1),
            "--- o\n+++ n\n@@ -1,2 +1,2 @@\n-a\n+A\n 1\n@@ -7,2 +7,2 @@\n 6\n-b\n+B\n");
}

TEST(UnifiedDiff, MovedLineIsARemovalAndAnAddition) {
  EXPECT_EQ(UnifiedDiff("x\ny\nz\n", "y\nz\nx\n", "o", "n", 0), "--- o\n+++ n\n@@ -1,1 +0,0 @@\n-x\n@@ -3,0 +3,1 @@\n+x\n");
}

}  // namespace
}  // namespace kse
