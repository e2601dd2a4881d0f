// A grid of bits stored row by row in 64-bit words, for scanning 64 cells per step with
// count-trailing-zeros (the block-based jumps of Harabor & Grastien, "Improving Jump Point
// Search", ICAPS 2014). Bit x of row y is cell x of that row; every row has one spare zero word
// at its end so a 64-bit window starting anywhere in the row can be read without a bounds check.
#pragma once

#include <cstdint>
#include <vector>

namespace swarmmap::planning {

class RowBitset {
 public:
  RowBitset() = default;
  RowBitset(int rows, int bits_per_row)
      : rows_(rows),
        words_(bits_per_row / 64 + 2),
        data_(static_cast<std::size_t>(rows) * words_, 0) {}

  void set(int row, int bit) {
    data_[static_cast<std::size_t>(row) * words_ + (bit >> 6)] |= std::uint64_t{1} << (bit & 63);
  }
  /// Bits pos .. pos + 63 of the row (pos >= 0), bit 0 of the result = bit pos.
  std::uint64_t window(int row, int pos) const {
    const std::uint64_t* w = data_.data() + static_cast<std::size_t>(row) * words_ + (pos >> 6);
    const int s = pos & 63;
    return s == 0 ? w[0] : (w[0] >> s) | (w[1] << (64 - s));
  }
  int rows() const { return rows_; }

 private:
  int rows_ = 0;
  int words_ = 0;
  std::vector<std::uint64_t> data_;
};

}  // namespace swarmmap::planning
