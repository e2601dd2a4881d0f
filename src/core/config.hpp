// Strict configuration reading over yaml-cpp. Every key a reader takes is marked used; finish()
// turns any key left unused into an Error naming the file, the line and the key, so a misspelt
// setting is never silently ignored (the Cartographer rule), with "did you mean" for a key the
// reader asked for. A required key that is missing while a near spelling of it is present is
// reported as that unknown key at its own line. Type and range errors name the key and line too.
// A key given twice in one mapping is an Error at its second line (yaml-cpp keeps the first),
// and text that is not UTF-8 is an Error where it is read. Values set from the command line
// (--set, --duration) are blamed on their flag, not on a line of the file. Departure from DESIGN.md
// ("core uses std only"): this one file uses yaml-cpp, because strict reading belongs to core and
// every module's loader needs it.
#pragma once

#include <yaml-cpp/yaml.h>

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace swarmmap {

class ConfigNode {
 public:
  /// Reads a YAML file; a syntax error becomes an Error at its line. A missing or unreadable
  /// file is an Error naming it.
  static ConfigNode load_file(const std::string& path);
  /// Parses YAML text; `name` stands for the file in messages.
  static ConfigNode parse(const std::string& text, const std::string& name);
  /// Errors about the node at key_path (as key_path() spells it) or below it name `flag` (for
  /// example "--set duration_s=5") instead of the file and line: the value came from there.
  void set_origin(const std::string& key_path, const std::string& flag);
  ConfigNode(YAML::Node node, std::string file, std::string key_path);

  const YAML::Node& yaml() const { return node_; }
  const std::string& file() const { return *file_; }
  /// Dotted path of this node from the root ("robots.0.pose"), for messages.
  const std::string& key_path() const { return key_path_; }
  /// 1-based line of this node in its file (0 when unknown).
  int line() const;

  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  bool is_null() const { return !node_ || node_.IsNull(); }
  std::size_t size() const { return node_.size(); }

  /// True when the map has the key (does not mark it used).
  bool has(const std::string& key) const;
  /// The child under key, marked used; an Error when absent. Requires a map.
  ConfigNode at(const std::string& key);
  /// The child under key, marked used, or nullopt when absent.
  std::optional<ConfigNode> find(const std::string& key);
  /// Element i of a sequence.
  ConfigNode item(std::size_t i) const;
  /// Every element of a sequence (an Error if this is not a sequence).
  std::vector<ConfigNode> items() const;
  /// Keys of a map in file order (does not mark them used).
  std::vector<std::string> keys() const;

  /// This scalar as T, or an Error naming the key, line and expected type.
  template <typename T>
  T as() const;
  /// A sequence of scalars as T.
  template <typename T>
  std::vector<T> as_vector() const;

  /// The value under key; an Error when absent.
  template <typename T>
  T get(const std::string& key) {
    return at(key).as<T>();
  }
  /// The value under key, or the default when absent.
  template <typename T>
  T get(const std::string& key, const T& fallback) {
    auto c = find(key);
    return c ? c->as<T>() : fallback;
  }
  /// A number under key (or the default) that must lie in [lo, hi].
  double get_in_range(const std::string& key, double fallback, double lo, double hi);
  double get_in_range(const std::string& key, double lo, double hi);
  /// This node as a number in [lo, hi]; +infinity (YAML .inf) only when hi is +infinity.
  double in_range(double lo, double hi) const;
  int get_int_in_range(const std::string& key, int fallback, int lo, int hi);
  /// A string that must be one of the allowed values.
  std::string get_choice(const std::string& key, const std::string& fallback,
                         const std::vector<std::string>& allowed);

  /// Checks that every key of this map was read; an Error naming the first unknown key.
  void finish() const;
  /// An Error at this node: "file:line: key_path: message".
  Error error(const std::string& message) const;

  void require_map() const;
  void require_sequence(std::size_t min_size = 0, std::size_t max_size = SIZE_MAX) const;

 private:
  YAML::Node node_;
  std::shared_ptr<const std::string> file_;
  std::string key_path_;
  std::shared_ptr<std::set<std::string>> used_;
  std::shared_ptr<std::set<std::string>> asked_;  // keys a reader looked for (did you mean)
  // (key path, flag) of values that came from the command line, shared by the whole tree.
  std::shared_ptr<std::vector<std::pair<std::string, std::string>>> origins_;
  ConfigNode(YAML::Node node, std::shared_ptr<const std::string> file, std::string key_path,
             std::shared_ptr<std::vector<std::pair<std::string, std::string>>> origins);
  // The flag that set key_path or a node above it, or nullptr.
  const std::string* origin_of(const std::string& key_path) const;
  Error error_at(const std::string& key_path, int line, const std::string& message) const;
};

/// Applies "a.b.c=value" to a YAML tree (value parsed as YAML; sequence indices allowed).
/// An Error when the text is not KEY=VALUE. Creates maps along the path as needed. Returns the
/// key path as ConfigNode::key_path() spells it ("robots[0].pose"), for set_origin.
std::string apply_override(YAML::Node root, const std::string& assignment);

/// Writes a YAML tree to text with block style (for scenario.resolved.yaml and the like).
std::string to_yaml_text(const YAML::Node& node);

}  // namespace swarmmap
