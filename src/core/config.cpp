#include "core/config.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <vector>

namespace swarmmap {

namespace {
template <typename T>
const char* type_name() {
  if constexpr (std::is_same_v<T, bool>)
    return "a boolean (true or false)";
  else if constexpr (std::is_integral_v<T>)
    return "an integer";
  else if constexpr (std::is_floating_point_v<T>)
    return "a number";
  else
    return "a string";
}
}  // namespace

ConfigNode ConfigNode::load_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path, 0, "cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), path);
}

namespace {

// Every reader takes a mapping's keys as names; a key that is itself a sequence or a mapping
// ({[a, b]: 1}, `? [a]`) would make yaml-cpp throw from deep inside a reader, so it is refused
// once, here, at its line. Iterative (an explicit stack), so that a deeply nested file cannot
// exhaust the call stack; bounded, because aliases can make a small file a huge tree ("billion
// laughs") that every reader would walk.
constexpr std::size_t kMaxYamlNodes = 1'000'000;

void check_keys_are_names(const YAML::Node& root, const std::string& name) {
  std::vector<YAML::Node> stack{root};
  std::size_t visited = 0;
  while (!stack.empty()) {
    if (++visited > kMaxYamlNodes)
      throw Error(
          name, 0,
          fmt::format("more than {} YAML nodes (aliases that expand too far?)", kMaxYamlNodes));
    const YAML::Node n = stack.back();
    stack.pop_back();
    if (n.IsMap()) {
      for (const auto& kv : n) {
        if (!kv.first.IsScalar()) {
          const YAML::Mark m = kv.first.Mark();
          throw Error(name, m.is_null() ? 0 : m.line + 1,
                      "a key must be a plain name, not a list or a mapping");
        }
        stack.push_back(kv.second);
      }
    } else if (n.IsSequence()) {
      for (const auto& item : n) stack.push_back(item);
    }
  }
}

}  // namespace

ConfigNode ConfigNode::parse(const std::string& text, const std::string& name) {
  try {
    YAML::Node root = YAML::Load(text);
    check_keys_are_names(root, name);
    return ConfigNode(std::move(root), std::make_shared<const std::string>(name), "");
  } catch (const YAML::Exception& e) {
    throw Error(name, e.mark.is_null() ? 0 : e.mark.line + 1, "YAML syntax error: " + e.msg);
  }
}

ConfigNode::ConfigNode(YAML::Node node, std::string file, std::string key_path)
    : ConfigNode(std::move(node), std::make_shared<const std::string>(std::move(file)),
                 std::move(key_path)) {}

ConfigNode::ConfigNode(YAML::Node node, std::shared_ptr<const std::string> file,
                       std::string key_path)
    : node_(std::move(node)),
      file_(std::move(file)),
      key_path_(std::move(key_path)),
      used_(std::make_shared<std::set<std::string>>()) {}

int ConfigNode::line() const {
  if (!node_) return 0;
  const YAML::Mark m = node_.Mark();
  return m.is_null() ? 0 : m.line + 1;
}

Error ConfigNode::error(const std::string& message) const {
  const std::string where = key_path_.empty() ? "" : key_path_ + ": ";
  return Error(*file_, line(), where + message);
}

void ConfigNode::require_map() const {
  if (!node_.IsMap()) throw error("expected a mapping of keys to values");
}

void ConfigNode::require_sequence(std::size_t min_size, std::size_t max_size) const {
  if (!node_.IsSequence()) throw error("expected a list");
  if (node_.size() < min_size || node_.size() > max_size) {
    if (min_size == max_size)
      throw error(fmt::format("expected a list of {} values, got {}", min_size, node_.size()));
    throw error(fmt::format("expected a list of {} to {} values, got {}", min_size,
                            max_size == SIZE_MAX ? std::string("any") : std::to_string(max_size),
                            node_.size()));
  }
}

bool ConfigNode::has(const std::string& key) const {
  return node_.IsMap() && node_[key];
}

ConfigNode ConfigNode::at(const std::string& key) {
  auto c = find(key);
  if (!c) throw error(fmt::format("missing required key '{}'", key));
  return *c;
}

std::optional<ConfigNode> ConfigNode::find(const std::string& key) {
  require_map();
  const YAML::Node child = node_[key];
  if (!child) return std::nullopt;
  used_->insert(key);
  return ConfigNode(child, file_, key_path_.empty() ? key : key_path_ + "." + key);
}

ConfigNode ConfigNode::item(std::size_t i) const {
  return ConfigNode(node_[i], file_, fmt::format("{}[{}]", key_path_, i));
}

std::vector<ConfigNode> ConfigNode::items() const {
  if (!node_.IsSequence()) throw error("expected a list");
  std::vector<ConfigNode> out;
  out.reserve(node_.size());
  for (std::size_t i = 0; i < node_.size(); ++i) out.push_back(item(i));
  return out;
}

std::vector<std::string> ConfigNode::keys() const {
  require_map();
  std::vector<std::string> out;
  for (const auto& kv : node_) out.push_back(kv.first.as<std::string>());
  return out;
}

template <typename T>
T ConfigNode::as() const {
  if (!node_ || !node_.IsScalar()) throw error(fmt::format("expected {}", type_name<T>()));
  try {
    T v = node_.as<T>();
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(v)) throw error("expected a finite number");
    }
    return v;
  } catch (const YAML::BadConversion&) {
    throw error(fmt::format("expected {}, got '{}'", type_name<T>(), node_.Scalar()));
  }
}

template <typename T>
std::vector<T> ConfigNode::as_vector() const {
  if (!node_.IsSequence()) throw error(fmt::format("expected a list of {} values", type_name<T>()));
  std::vector<T> out;
  for (const auto& c : items()) out.push_back(c.as<T>());
  return out;
}

template bool ConfigNode::as<bool>() const;
template int ConfigNode::as<int>() const;
template long ConfigNode::as<long>() const;
template unsigned ConfigNode::as<unsigned>() const;
template unsigned long ConfigNode::as<unsigned long>() const;
template long long ConfigNode::as<long long>() const;
template unsigned long long ConfigNode::as<unsigned long long>() const;
template double ConfigNode::as<double>() const;
template std::string ConfigNode::as<std::string>() const;
template std::vector<double> ConfigNode::as_vector<double>() const;
template std::vector<int> ConfigNode::as_vector<int>() const;
template std::vector<std::string> ConfigNode::as_vector<std::string>() const;

namespace {

// YAML 1.2's positive infinity (.inf, .Inf, .INF, optionally with a +).
bool is_yaml_infinity(const YAML::Node& n) {
  if (!n.IsScalar()) return false;
  std::string v = n.Scalar();
  if (!v.empty() && v[0] == '+') v.erase(0, 1);
  return v == ".inf" || v == ".Inf" || v == ".INF";
}

}  // namespace

// A number in [lo, hi]. Numbers are finite, except that a range open to +infinity (a radio's
// unlimited range, say) takes YAML's .inf, which is also what scenario.resolved.yaml writes for
// such a default, so that a resolved file reads back as it was.
double ConfigNode::in_range(double lo, double hi) const {
  if (hi == std::numeric_limits<double>::infinity() && is_yaml_infinity(node_)) return hi;
  const double v = as<double>();
  if (v < lo || v > hi) throw error(fmt::format("value {} is out of range [{}, {}]", v, lo, hi));
  return v;
}

double ConfigNode::get_in_range(const std::string& key, double fallback, double lo, double hi) {
  auto c = find(key);
  if (!c) return fallback;
  return c->in_range(lo, hi);
}

double ConfigNode::get_in_range(const std::string& key, double lo, double hi) {
  return at(key).in_range(lo, hi);
}

int ConfigNode::get_int_in_range(const std::string& key, int fallback, int lo, int hi) {
  auto c = find(key);
  if (!c) return fallback;
  const int v = c->as<int>();
  if (v < lo || v > hi) throw c->error(fmt::format("value {} is out of range [{}, {}]", v, lo, hi));
  return v;
}

std::string ConfigNode::get_choice(const std::string& key, const std::string& fallback,
                                   const std::vector<std::string>& allowed) {
  auto c = find(key);
  if (!c) return fallback;
  const auto v = c->as<std::string>();
  for (const auto& a : allowed)
    if (a == v) return v;
  throw c->error(fmt::format("'{}' is not one of: {}", v, fmt::join(allowed, ", ")));
}

void ConfigNode::finish() const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    const auto key = kv.first.as<std::string>();
    if (!used_->count(key)) {
      const YAML::Mark m = kv.first.Mark();
      const std::string where = key_path_.empty() ? "" : " in '" + key_path_ + "'";
      throw Error(*file_, m.is_null() ? 0 : m.line + 1,
                  fmt::format("unknown key '{}'{}", key, where));
    }
  }
}

void apply_override(YAML::Node root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw Error(fmt::format("--set '{}': expected KEY=VALUE", assignment));
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(fmt::format("--set '{}': value is not valid YAML: {}", assignment, e.msg));
  }
  std::vector<std::string> parts;
  std::string part;
  std::stringstream ks(key);
  while (std::getline(ks, part, '.')) {
    if (part.empty()) throw Error(fmt::format("--set '{}': empty key component", assignment));
    parts.push_back(part);
  }
  // yaml-cpp nodes are handles: walk by reassigning a reference chain via recursion.
  std::function<void(YAML::Node, std::size_t)> set = [&](YAML::Node node, std::size_t i) {
    const std::string& p = parts[i];
    const bool last = i + 1 == parts.size();
    if (node.IsSequence()) {
      std::size_t idx = 0;
      try {
        idx = std::stoul(p);
      } catch (...) {
        throw Error(fmt::format("--set '{}': '{}' is a list; expected an index", assignment, p));
      }
      if (idx >= node.size())
        throw Error(
            fmt::format("--set '{}': index {} is past the end of the list", assignment, idx));
      if (last)
        node[idx] = value;
      else
        set(node[idx], i + 1);
      return;
    }
    if (!node.IsMap() && !node.IsNull() && node.IsDefined())
      throw Error(fmt::format("--set '{}': '{}' is not a mapping", assignment, p));
    if (last) {
      node[p] = value;
    } else {
      if (!node[p]) node[p] = YAML::Node(YAML::NodeType::Map);
      set(node[p], i + 1);
    }
  };
  set(root, 0);
}

std::string to_yaml_text(const YAML::Node& node) {
  YAML::Emitter out;
  out << node;
  return std::string(out.c_str()) + "\n";
}

}  // namespace swarmmap
