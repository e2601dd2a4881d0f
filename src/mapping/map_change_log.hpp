// The version counter and change boxes a Map hands out (Map::version, Map::changed_since), kept
// for any map kind: the boxes of the last kKeep changes, and one box over all older ones, so that
// a consumer that fell behind gets a box too large rather than too small. No allocation.
#pragma once

#include <array>
#include <cstdint>

#include "mapping/map.hpp"

namespace swarmmap::mapping {

class MapChangeLog {
 public:
  static constexpr std::size_t kKeep = 64;

  std::uint64_t version() const { return version_; }
  /// One change covering `box`: the version goes up by one.
  void record(const MapBox& box) {
    ++version_;
    Entry& slot = recent_[version_ % kKeep];
    if (slot.version != 0) older_.add(slot.box);  // pushed out of the history
    if (slot.version != 0) dropped_up_to_ = slot.version;
    slot = {version_, box};
  }
  /// A box over every change after version v.
  MapBox since(std::uint64_t v) const {
    MapBox b;
    if (v >= version_) return b;
    if (v < dropped_up_to_) b.add(older_);
    for (const Entry& e : recent_)
      if (e.version > v) b.add(e.box);
    return b;
  }

 private:
  struct Entry {
    std::uint64_t version = 0;  // 0: unused
    MapBox box;
  };
  std::uint64_t version_ = 0;
  std::array<Entry, kKeep> recent_{};
  MapBox older_;
  std::uint64_t dropped_up_to_ = 0;
};

}  // namespace swarmmap::mapping
