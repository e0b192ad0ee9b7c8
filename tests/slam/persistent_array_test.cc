#include "laserslam/slam/persistent_array.h"

#include <gtest/gtest.h>

#include <vector>

namespace laserslam {
namespace {

TEST(PersistentArray, PushBackAndReadAcrossLevels) {
  PersistentArray<int> array;
  EXPECT_TRUE(array.empty());
  for (int i = 0; i < 5000; ++i) array.push_back(i * 3);  // three levels of 16-way nodes
  ASSERT_EQ(array.size(), 5000U);
  for (int i = 0; i < 5000; ++i) ASSERT_EQ(array[static_cast<std::size_t>(i)], i * 3);
  std::vector<int> visited;
  array.for_each([&](std::size_t index, int value) {
    EXPECT_EQ(value, static_cast<int>(index) * 3);
    visited.push_back(value);
  });
  EXPECT_EQ(visited.size(), 5000U);
}

TEST(PersistentArray, CopiesShareUntilWrittenAndNeverSeeEachOthersWrites) {
  PersistentArray<int> original;
  for (int i = 0; i < 1000; ++i) original.push_back(i);
  PersistentArray<int> copy = original;
  EXPECT_TRUE(copy.shares_leaf_with(original, 0));
  EXPECT_TRUE(copy.shares_leaf_with(original, 999));
  copy.set(500, -1);
  copy.push_back(1000);
  EXPECT_EQ(copy[500], -1);
  EXPECT_EQ(original[500], 500);
  EXPECT_EQ(original.size(), 1000U);
  EXPECT_EQ(copy.size(), 1001U);
  // Only the written path was copied: the leaf of 500 differs, its neighbours' are shared.
  EXPECT_FALSE(copy.shares_leaf_with(original, 500));
  EXPECT_TRUE(copy.shares_leaf_with(original, 400));
  EXPECT_TRUE(copy.shares_leaf_with(original, 600));
}

TEST(PersistentArray, GrowingTheRootKeepsCopiesIntact) {
  PersistentArray<int> small;
  for (int i = 0; i < 256; ++i) small.push_back(i);  // exactly full at two levels
  PersistentArray<int> grown = small;
  grown.push_back(256);  // needs a new root
  EXPECT_EQ(grown[256], 256);
  EXPECT_EQ(grown[17], 17);
  EXPECT_EQ(small.size(), 256U);
  EXPECT_TRUE(grown.shares_leaf_with(small, 17));
}

}  // namespace
}  // namespace laserslam
