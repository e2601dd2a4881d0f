// A generic event's data: named numbers, integers and texts, in the order they were put, written
// as one JSON object (`data`) on the event's line in events.jsonl. Any brain part may attach it
// to an event without the recorder or the writer knowing what it means (the thesis explorer's
// node keeps its own payload). Units are in the keys (`_m`, `_s`, `_m2`).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace swarmmap {

struct EventValue {
  enum class Type { Number, Integer, Text };
  std::string key;
  Type type = Type::Number;
  double number = 0.0;
  std::int64_t integer = 0;
  std::string text;
};

/// Empty: the event has no data (and its line no `data` key).
struct EventData {
  std::vector<EventValue> values;

  bool empty() const { return values.empty(); }
  EventData& num(std::string key, double v) {
    values.push_back({std::move(key), EventValue::Type::Number, v, 0, {}});
    return *this;
  }
  EventData& integer(std::string key, std::int64_t v) {
    values.push_back({std::move(key), EventValue::Type::Integer, 0.0, v, {}});
    return *this;
  }
  EventData& text(std::string key, std::string v) {
    values.push_back({std::move(key), EventValue::Type::Text, 0.0, 0, std::move(v)});
    return *this;
  }
  /// The value of `key`, or nullptr (for tests and readers).
  const EventValue* find(const std::string& key) const {
    for (const EventValue& v : values)
      if (v.key == key) return &v;
    return nullptr;
  }
};

}  // namespace swarmmap
