#pragma once

#include <array>
#include <cassert>
#include <cstddef>
#include <memory>
#include <utility>

namespace laserslam {

// An indexable sequence whose copies share storage: a 16-ary trie of immutable nodes held by
// shared_ptr. Changing or appending an element copies only the nodes on its path (one leaf of 16
// elements and one node per level, log16 n), so copying a whole array (a particle's landmark map
// at resampling) is O(1) and two copies cost only the paths where they differ (Montemerlo's
// FastSLAM landmark tree). Nodes are never modified after they are made, so copies may be read
// and changed from different threads without locks.
template <typename T>
class PersistentArray {
 public:
  static constexpr int kBits = 4;
  static constexpr std::size_t kWidth = std::size_t{1} << kBits;
  static constexpr std::size_t kMask = kWidth - 1;

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }

  const T& operator[](std::size_t index) const {
    assert(index < size_);
    const Branch* branch = root_.get();
    for (int level = height_; level > 1; --level)
      branch = branch->branches[digit(index, level)].get();
    return branch->leaves[digit(index, 1)]->values[index & kMask];
  }

  // Replaces element `index` (path copy).
  void set(std::size_t index, T value) {
    assert(index < size_);
    root_ = with_value(root_.get(), height_, index, std::move(value));
  }

  void push_back(T value) {
    if (size_ == capacity()) {
      // Grow by one level: the old root becomes the first child of a new root.
      auto root = std::make_shared<Branch>();
      if (root_) root->branches[0] = std::move(root_);
      root_ = std::move(root);
      ++height_;
    }
    root_ = with_value(root_.get(), height_, size_, std::move(value));
    ++size_;
  }

  // Calls f(index, element) in index order.
  template <typename F>
  void for_each(F&& f) const {
    if (root_) visit(*root_, height_, 0, f);
  }

  // Whether both arrays hold the same storage for element `index` (tests of sharing).
  bool shares_leaf_with(const PersistentArray& other, std::size_t index) const {
    return leaf_of(index) == other.leaf_of(index);
  }

 private:
  struct Leaf {
    std::array<T, kWidth> values{};
  };
  struct Branch {
    std::array<std::shared_ptr<const Branch>, kWidth> branches{};  // levels above 1
    std::array<std::shared_ptr<const Leaf>, kWidth> leaves{};      // level 1
  };

  static std::size_t digit(std::size_t index, int level) {
    return (index >> (kBits * level)) & kMask;
  }
  std::size_t capacity() const {
    return height_ == 0 ? 0 : std::size_t{1} << (kBits * (height_ + 1));
  }

  // A copy of `branch` (or a new branch when null) at `level` with element `index` set.
  static std::shared_ptr<const Branch> with_value(const Branch* branch, int level,
                                                  std::size_t index, T value) {
    auto copy = branch ? std::make_shared<Branch>(*branch) : std::make_shared<Branch>();
    const std::size_t slot = digit(index, level);
    if (level == 1) {
      const Leaf* leaf = copy->leaves[slot].get();
      auto leaf_copy = leaf ? std::make_shared<Leaf>(*leaf) : std::make_shared<Leaf>();
      leaf_copy->values[index & kMask] = std::move(value);
      copy->leaves[slot] = std::move(leaf_copy);
    } else {
      copy->branches[slot] =
          with_value(copy->branches[slot].get(), level - 1, index, std::move(value));
    }
    return copy;
  }

  template <typename F>
  void visit(const Branch& branch, int level, std::size_t base, F& f) const {
    for (std::size_t slot = 0; slot < kWidth; ++slot) {
      const std::size_t start = base + (slot << (kBits * level));
      if (start >= size_) return;
      if (level == 1) {
        const Leaf& leaf = *branch.leaves[slot];
        for (std::size_t i = 0; i < kWidth && start + i < size_; ++i) f(start + i, leaf.values[i]);
      } else {
        visit(*branch.branches[slot], level - 1, start, f);
      }
    }
  }

  const Leaf* leaf_of(std::size_t index) const {
    const Branch* branch = root_.get();
    for (int level = height_; level > 1; --level)
      branch = branch->branches[digit(index, level)].get();
    return branch->leaves[digit(index, 1)].get();
  }

  std::shared_ptr<const Branch> root_;
  int height_ = 0;  // branch levels; the leaves sit below level 1
  std::size_t size_ = 0;
};

}  // namespace laserslam
