// A dense row-major 2D array addressed by (x, y) = (column, row). What a row means (north-up or
// file order) is stated by the owner of the grid; Grid itself only stores cells.
#pragma once

#include <cassert>
#include <cstddef>
#include <vector>

namespace swarmmap {

template <typename T>
class Grid {
 public:
  Grid() = default;
  Grid(int width, int height, T fill = T{})
      : width_(width), height_(height), cells_(static_cast<std::size_t>(width) * height, fill) {
    assert(width >= 0 && height >= 0);
  }

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t size() const { return cells_.size(); }
  bool empty() const { return cells_.empty(); }

  bool in_bounds(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  std::size_t index(int x, int y) const {
    assert(in_bounds(x, y));
    return static_cast<std::size_t>(y) * width_ + x;
  }
  T& operator()(int x, int y) { return cells_[index(x, y)]; }
  const T& operator()(int x, int y) const { return cells_[index(x, y)]; }
  T& operator[](std::size_t i) { return cells_[i]; }
  const T& operator[](std::size_t i) const { return cells_[i]; }

  void fill(T v) { std::fill(cells_.begin(), cells_.end(), v); }
  /// Reshapes to width x height, every cell `fill`; keeps the storage when it is large enough
  /// (a buffer reused from call to call allocates only when it must grow).
  void assign(int width, int height, T fill = T{}) {
    assert(width >= 0 && height >= 0);
    width_ = width;
    height_ = height;
    cells_.assign(static_cast<std::size_t>(width) * height, fill);
  }
  T* data() { return cells_.data(); }
  const T* data() const { return cells_.data(); }
  const std::vector<T>& cells() const { return cells_; }
  std::vector<T>& cells() { return cells_; }

  bool operator==(const Grid&) const = default;

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<T> cells_;
};

}  // namespace swarmmap
