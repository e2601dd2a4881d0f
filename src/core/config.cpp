#include "core/config.hpp"
#include "core/open_failure.hpp"

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

#include "core/text.hpp"

namespace swarmmap {

namespace {
// A mapping's key as text for messages (a key may itself be a list or a mapping).
std::string key_text(const YAML::Node& k) {
  return k.IsScalar() ? k.Scalar() : std::string("(a non-scalar key)");
}

// "[lo, hi]", or the one side that means something: a bound of +-inf or beyond 1e300 (DBL_MAX)
// is not worth printing.
std::string range_text(double lo, double hi) {
  const bool no_lo = !(lo > -1e300), no_hi = !(hi < 1e300);
  if (no_lo && no_hi) return "(must be finite)";
  if (no_hi) return fmt::format("(must be >= {})", lo);
  if (no_lo) return fmt::format("(must be <= {})", hi);
  return fmt::format("[{}, {}]", lo, hi);
}

// Walks the parser's events of the first document and throws at the second occurrence of a key
// in one mapping. yaml-cpp's tree keeps both pairs and every lookup finds the first, so a later
// value would be ignored without a word. Events, not the tree: an alias is one event, never
// expanded (a tree walk could be made exponential by nested aliases).
class DuplicateKeyCheck : public YAML::EventHandler {
 public:
  explicit DuplicateKeyCheck(const std::string& name) : name_(name) {}
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override { done(); }
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override { done(); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string& value) override {
    if (!stack_.empty() && stack_.back().map && stack_.back().expect_key && value != "<<") {
      const int line = mark.is_null() ? 0 : mark.line + 1;
      const auto [it, fresh] = stack_.back().keys.emplace(value, line);
      if (!fresh)
        throw Error(name_, line,
                    fmt::format("duplicate key {} (first given at line {})", quote_text(value),
                                it->second));
    }
    done();
  }
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    stack_.push_back({false, false, {}});
  }
  void OnSequenceEnd() override { end(); }
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    stack_.push_back({true, true, {}});
  }
  void OnMapEnd() override { end(); }

 private:
  struct Frame {
    bool map;
    bool expect_key;
    std::map<std::string, int> keys;  // key -> line of its first occurrence
  };
  // A node ended: in a mapping, a key is followed by its value and a value by the next key.
  void done() {
    if (!stack_.empty() && stack_.back().map) stack_.back().expect_key = !stack_.back().expect_key;
  }
  void end() {
    stack_.pop_back();
    done();
  }
  const std::string& name_;
  std::vector<Frame> stack_;
};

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
  if (!in) throw Error(path, 0, open_failure_reason(path));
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
    std::stringstream in(text);
    YAML::Parser parser(in);
    DuplicateKeyCheck check(name);
    parser.HandleNextDocument(check);
    return ConfigNode(std::move(root), name, "");
  } catch (const YAML::Exception& e) {
    throw Error(name, e.mark.is_null() ? 0 : e.mark.line + 1,
                "YAML syntax error: " + escape_text(e.msg));
  }
}

ConfigNode::ConfigNode(YAML::Node node, std::string file, std::string key_path)
    : ConfigNode(std::move(node), std::make_shared<const std::string>(std::move(file)),
                 std::move(key_path),
                 std::make_shared<std::vector<std::pair<std::string, std::string>>>()) {}

ConfigNode::ConfigNode(YAML::Node node, std::shared_ptr<const std::string> file,
                       std::string key_path,
                       std::shared_ptr<std::vector<std::pair<std::string, std::string>>> origins)
    : node_(std::move(node)),
      file_(std::move(file)),
      key_path_(std::move(key_path)),
      used_(std::make_shared<std::set<std::string>>()),
      asked_(std::make_shared<std::set<std::string>>()),
      origins_(std::move(origins)) {}

void ConfigNode::set_origin(const std::string& key_path, const std::string& flag) {
  origins_->emplace_back(key_path, flag);
}

const std::string* ConfigNode::origin_of(const std::string& path) const {
  const std::string* found = nullptr;  // the last flag wins, as its value did
  for (const auto& [p, flag] : *origins_) {
    const bool below = path.size() > p.size() && path.compare(0, p.size(), p) == 0 &&
                       (path[p.size()] == '.' || path[p.size()] == '[');
    if (path == p || (below && !p.empty())) found = &flag;
  }
  return found;
}

Error ConfigNode::error_at(const std::string& path, int line, const std::string& message) const {
  if (const std::string* flag = origin_of(path)) return Error(*flag + ": " + message);
  return Error(*file_, line, message);
}

int ConfigNode::line() const {
  if (!node_) return 0;
  const YAML::Mark m = node_.Mark();
  return m.is_null() ? 0 : m.line + 1;
}

Error ConfigNode::error(const std::string& message) const {
  const std::string where = key_path_.empty() ? "" : key_path_ + ": ";
  return error_at(key_path_, line(), where + message);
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
  asked_->insert(key);
  return node_.IsMap() && node_[key];
}

ConfigNode ConfigNode::at(const std::string& key) {
  auto c = find(key);
  if (c) return *c;
  // A misspelling of the required key is the mistake to report, at its own line.
  for (const auto& kv : node_) {
    const std::string k = key_text(kv.first);
    if (used_->count(k) || nearest_name(k, {key}).empty()) continue;
    const YAML::Mark m = kv.first.Mark();
    const std::string where = key_path_.empty() ? "" : fmt::format(" in {}", quote_text(key_path_));
    throw error_at(key_path_.empty() ? k : key_path_ + "." + k, m.is_null() ? 0 : m.line + 1,
                   fmt::format("unknown key {}{}{}", quote_text(k), where, did_you_mean(k, {key})));
  }
  throw error(fmt::format("missing required key {}", quote_text(key)));
}

std::optional<ConfigNode> ConfigNode::find(const std::string& key) {
  require_map();
  asked_->insert(key);
  const YAML::Node child = node_[key];
  if (!child) return std::nullopt;
  used_->insert(key);
  return ConfigNode(child, file_, key_path_.empty() ? key : key_path_ + "." + key, origins_);
}

ConfigNode ConfigNode::item(std::size_t i) const {
  return ConfigNode(node_[i], file_, fmt::format("{}[{}]", key_path_, i), origins_);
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
  for (const auto& kv : node_) {
    const ConfigNode key(kv.first, file_, key_path_, origins_);
    out.push_back(key.as<std::string>());  // a name used as a key is text: UTF-8 checked
  }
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
    if constexpr (std::is_same_v<T, std::string>) {
      // Names and labels end up in JSON and on terminals: only well-formed UTF-8 text.
      const std::size_t bad = first_invalid_utf8(v);
      if (bad != v.size())
        throw error(fmt::format("text {} is not valid UTF-8 (byte {})", quote_text(v), bad + 1));
    }
    return v;
  } catch (const YAML::BadConversion&) {
    throw error(fmt::format("expected {}, got {}", type_name<T>(), quote_text(node_.Scalar())));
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
  if (v < lo || v > hi)
    throw error(fmt::format("value {} is out of range {}", v, range_text(lo, hi)));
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
  throw c->error(fmt::format("{} is not one of: {}{}", quote_text(v), fmt::join(allowed, ", "),
                             did_you_mean(v, allowed)));
}

void ConfigNode::finish() const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    const auto key = key_text(kv.first);
    if (!used_->count(key)) {
      const YAML::Mark m = kv.first.Mark();
      const std::string where =
          key_path_.empty() ? "" : fmt::format(" in {}", quote_text(key_path_));
      const std::vector<std::string> asked(asked_->begin(), asked_->end());
      throw error_at(
          key_path_.empty() ? key : key_path_ + "." + key, m.is_null() ? 0 : m.line + 1,
          fmt::format("unknown key {}{}{}", quote_text(key), where, did_you_mean(key, asked)));
    }
  }
}

std::string apply_override(YAML::Node root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw Error(fmt::format("--set {}: expected KEY=VALUE", quote_text(assignment)));
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(fmt::format("--set {}: value is not valid YAML: {}", quote_text(assignment),
                            escape_text(e.msg)));
  }
  std::vector<std::string> parts;
  std::string part;
  std::stringstream ks(key);
  while (std::getline(ks, part, '.')) {
    if (part.empty())
      throw Error(fmt::format("--set {}: empty key component", quote_text(assignment)));
    parts.push_back(part);
  }
  // yaml-cpp nodes are handles: walk by reassigning a reference chain via recursion.
  std::string path;  // as ConfigNode spells it
  std::function<void(YAML::Node, std::size_t)> set = [&](YAML::Node node, std::size_t i) {
    const std::string& p = parts[i];
    const bool last = i + 1 == parts.size();
    path += node.IsSequence() ? "[" + p + "]" : (path.empty() ? p : "." + p);
    if (node.IsSequence()) {
      std::size_t idx = 0;
      try {
        idx = std::stoul(p);
      } catch (...) {
        throw Error(fmt::format("--set {}: {} is a list; expected an index", quote_text(assignment),
                                quote_text(p)));
      }
      if (idx >= node.size())
        throw Error(fmt::format("--set {}: index {} is past the end of the list",
                                quote_text(assignment), idx));
      if (last)
        node[idx] = value;
      else
        set(node[idx], i + 1);
      return;
    }
    if (!node.IsMap() && !node.IsNull() && node.IsDefined())
      throw Error(
          fmt::format("--set {}: {} is not a mapping", quote_text(assignment), quote_text(p)));
    if (last) {
      node[p] = value;
    } else {
      if (!node[p]) node[p] = YAML::Node(YAML::NodeType::Map);
      set(node[p], i + 1);
    }
  };
  set(root, 0);
  return path;
}

std::string to_yaml_text(const YAML::Node& node) {
  YAML::Emitter out;
  out << node;
  return std::string(out.c_str()) + "\n";
}

}  // namespace swarmmap
