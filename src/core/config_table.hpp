// One table per configuration struct: each row names a key, how it is read strictly from a
// ConfigNode (range, choices), how it is written back for scenario.resolved.yaml, and what it
// means, so that reading, the resolved file and the docs cannot drift apart. A row reaches its
// member through an accessor written once as a generic lambda, `[](auto& c) -> auto& { return
// c.field; }`, which serves both the reader (T&) and the writer (const T&); nested members work
// the same way. Rows are read and written in table order (the order of the resolved file).
#pragma once

#include <yaml-cpp/yaml.h>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/config.hpp"

namespace swarmmap {

template <typename T>
class ConfigTable {
 public:
  struct Row {
    std::string key;
    std::string values;   ///< the accepted values, for the docs ("[0, 1]", "literal | random")
    std::string meaning;  ///< what it is, with units
    std::function<void(ConfigNode&, T&)> read;
    std::function<void(const T&, YAML::Node&)> write;
  };

  /// A number in [lo, hi] (either may be infinite).
  template <typename Get>
  ConfigTable& number(std::string key, Get get, double lo, double hi, std::string meaning) {
    return row(std::move(key), fmt::format("[{}, {}]", lo, hi), std::move(meaning), get,
               [lo, hi](ConfigNode& n, const std::string& k, double v) {
                 return n.get_in_range(k, v, lo, hi);
               });
  }
  /// An integer in [lo, hi].
  template <typename Get>
  ConfigTable& integer(std::string key, Get get, int lo, int hi, std::string meaning) {
    return row(std::move(key), fmt::format("{} .. {}", lo, hi), std::move(meaning), get,
               [lo, hi](ConfigNode& n, const std::string& k, int v) {
                 return n.get_int_in_range(k, v, lo, hi);
               });
  }
  /// true or false.
  template <typename Get>
  ConfigTable& flag(std::string key, Get get, std::string meaning) {
    return row(std::move(key), "true | false", std::move(meaning), get,
               [](ConfigNode& n, const std::string& k, bool v) { return n.get<bool>(k, v); });
  }
  /// One of named values, each standing for a value of the member (an enum, a string).
  template <typename Get, typename V>
  ConfigTable& choice(std::string key, Get get, std::vector<std::pair<std::string, V>> values,
                      std::string meaning) {
    std::vector<std::string> names;
    for (const auto& [name, v] : values) names.push_back(name);
    Row r{key, fmt::format("{}", fmt::join(names, " | ")), std::move(meaning), nullptr, nullptr};
    r.read = [key, get, values, names](ConfigNode& n, T& c) {
      V& v = get(c);
      const std::string picked = n.get_choice(key, name_of(values, v), names);
      for (const auto& [name, value] : values)
        if (name == picked) v = value;
    };
    r.write = [key, get, values](const T& c, YAML::Node& n) { n[key] = name_of(values, get(c)); };
    rows_.push_back(std::move(r));
    return *this;
  }
  /// Anything else: the caller's own reader and writer.
  ConfigTable& custom(std::string key, std::string values, std::string meaning,
                      std::function<void(ConfigNode&, T&)> read,
                      std::function<void(const T&, YAML::Node&)> write) {
    rows_.push_back(
        {std::move(key), std::move(values), std::move(meaning), std::move(read), std::move(write)});
    return *this;
  }

  /// Reads every row's key present in the map n; absent keys keep c's value. Does not call
  /// finish(): the caller may read keys of its own first.
  void read(ConfigNode& n, T& c) const {
    for (const Row& r : rows_) r.read(n, c);
  }
  /// A whole map of these settings: every key read onto `c`, then finish() (an unknown key is an
  /// Error at its line).
  T read_map(ConfigNode n, T c = T{}) const {
    n.require_map();
    read(n, c);
    n.finish();
    return c;
  }
  /// Every row as a YAML map.
  YAML::Node to_yaml(const T& c) const {
    YAML::Node n;
    write(c, n);
    return n;
  }
  /// Writes every row (defaults included) into n.
  void write(const T& c, YAML::Node& n) const {
    for (const Row& r : rows_) r.write(c, n);
  }
  /// A markdown table of the keys with their values in `defaults`, for docs/.
  std::string markdown(const T& defaults, const std::string& prefix = "") const {
    std::string md = "| key | default | values | meaning |\n|---|---|---|---|\n";
    for (const Row& r : rows_) {
      YAML::Node n;
      r.write(defaults, n);
      md += fmt::format("| `{}{}` | `{}` | {} | {} |\n", prefix, r.key, shortest(n[r.key]),
                        cell(r.values), cell(r.meaning));
    }
    return md;
  }
  const std::vector<Row>& rows() const { return rows_; }

 private:
  // A row whose value is read by read_value(node, key, current) and written as it is.
  template <typename Get, typename ReadValue>
  ConfigTable& row(std::string key, std::string values, std::string meaning, Get get,
                   ReadValue read_value) {
    Row r{key, std::move(values), std::move(meaning), nullptr, nullptr};
    r.read = [key, get, read_value](ConfigNode& n, T& c) {
      auto& v = get(c);
      v = read_value(n, key, v);
    };
    r.write = [key, get](const T& c, YAML::Node& n) { n[key] = get(c); };
    rows_.push_back(std::move(r));
    return *this;
  }
  // A value as people write it: numbers in their shortest form (0.08, not 0.0800000001).
  static std::string shortest(const YAML::Node& v) {
    double d = 0.0;
    if (v.IsScalar() && YAML::convert<double>::decode(v, d)) return fmt::format("{}", d);
    return YAML::Dump(v);
  }
  // A markdown table cell: '|' escaped.
  static std::string cell(const std::string& text) {
    std::string out;
    for (char ch : text) {
      if (ch == '|') out += '\\';
      out += ch;
    }
    return out;
  }
  template <typename V>
  static std::string name_of(const std::vector<std::pair<std::string, V>>& values, const V& v) {
    for (const auto& [name, value] : values)
      if (value == v) return name;
    return values.empty() ? std::string() : values.front().first;
  }
  std::vector<Row> rows_;
};

}  // namespace swarmmap
