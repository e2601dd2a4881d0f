#include "world/stage_world.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <set>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/text.hpp"
#include "world/bitmap_world.hpp"

namespace swarmmap::world {

namespace fs = std::filesystem;

namespace {

// ---- tokens -------------------------------------------------------------------------------------

enum class Tok { Word, String, Open, Close, TupleOpen, TupleClose, End };

struct Token {
  Tok kind = Tok::End;
  std::string text;
  int line = 0;
};

std::vector<Token> tokenize(const std::string& text, const std::string& file) {
  std::vector<Token> out;
  int line = 1;
  std::size_t i = 0;
  const std::size_t n = text.size();
  auto special = [](char c) {
    return c == '(' || c == ')' || c == '[' || c == ']' || c == '"' || c == '#';
  };
  while (i < n) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      ++i;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++i;
    } else if (c == '#') {
      while (i < n && text[i] != '\n') ++i;
    } else if (c == '"') {
      const int start = line;
      std::size_t j = i + 1;
      while (j < n && text[j] != '"' && text[j] != '\n') ++j;
      if (j >= n || text[j] != '"') throw Error(file, start, "string not closed on its line");
      out.push_back({Tok::String, text.substr(i + 1, j - i - 1), line});
      i = j + 1;
    } else if (special(c)) {
      out.push_back({c == '('   ? Tok::Open
                     : c == ')' ? Tok::Close
                     : c == '[' ? Tok::TupleOpen
                                : Tok::TupleClose,
                     std::string(1, c), line});
      ++i;
    } else {
      std::size_t j = i;
      while (j < n && !special(text[j]) && !std::isspace(static_cast<unsigned char>(text[j]))) ++j;
      out.push_back({Tok::Word, text.substr(i, j - i), line});
      i = j;
    }
  }
  out.push_back({Tok::End, "", line});
  return out;
}

// ---- the document -------------------------------------------------------------------------------

struct Property {
  std::string key;
  std::vector<Token> values;  ///< one value, or the items of a tuple
  bool tuple = false;
  int line = 0;
  std::string file;
};

struct Entity {
  std::string type;
  std::string file;
  int line = 0;
  std::vector<Property> props;
  std::vector<Entity> children;
};

struct Define {
  std::string parent;
  Entity body;
};

struct Document {
  std::vector<Entity> entities;
  std::vector<Property> globals;
  std::map<std::string, Define> defines;
  std::set<std::string> included;  ///< canonical paths read (an include read twice is skipped)
};

std::string describe(const Token& t) {
  switch (t.kind) {
    case Tok::End:
      return "the end of the file";
    case Tok::String:
      return "string " + quote_text(t.text);
    default:
      return quote_text(t.text);
  }
}

class Parser {
 public:
  Parser(const std::vector<Token>& t, std::string file) : t_(t), file_(std::move(file)) {}

  const Token& peek() const { return t_[i_]; }
  const Token& next() { return t_[i_ < t_.size() - 1 ? i_++ : i_]; }
  [[noreturn]] void fail(const Token& at, const std::string& what) const {
    throw Error(file_, at.line, what);
  }
  const Token& expect(Tok kind, const std::string& what) {
    const Token& t = next();
    if (t.kind != kind) fail(t, fmt::format("expected {}, found {}", what, describe(t)));
    return t;
  }

  // `key value` after key: a word, a string or a tuple.
  Property value(const Token& key) {
    Property p{key.text, {}, false, key.line, file_};
    const Token& v = next();
    if (v.kind == Tok::Word || v.kind == Tok::String) {
      p.values.push_back(v);
    } else if (v.kind == Tok::TupleOpen) {
      p.tuple = true;
      for (;;) {
        const Token& x = next();
        if (x.kind == Tok::TupleClose) break;
        if (x.kind != Tok::Word && x.kind != Tok::String)
          fail(x, fmt::format("tuple of '{}' opened at line {}: expected a value or ']', found {}",
                              key.text, v.line, describe(x)));
        p.values.push_back(x);
      }
      if (peek().kind == Tok::TupleOpen)
        fail(peek(), fmt::format("'{}': indexed properties (old Stage's key[i] [...]) are not "
                                 "read; write one tuple",
                                 key.text));
    } else {
      fail(v, fmt::format("property '{}' has no value (found {})", key.text, describe(v)));
    }
    return p;
  }

  // The inside of `type ( ... )` after '(' up to its ')'.
  void body(Entity& e, const Token& open) {
    for (;;) {
      const Token& t = next();
      if (t.kind == Tok::Close) return;
      if (t.kind == Tok::End)
        fail(t, fmt::format("'(' of '{}' at line {} is never closed", e.type, open.line));
      if (t.kind != Tok::Word)
        fail(t, fmt::format("expected a property name, found {}", describe(t)));
      if (peek().kind == Tok::Open) {
        const Token& o = next();
        Entity child{t.text, file_, t.line, {}, {}};
        body(child, o);
        e.children.push_back(std::move(child));
      } else {
        e.props.push_back(value(t));
      }
    }
  }

 private:
  const std::vector<Token>& t_;
  std::size_t i_ = 0;
  std::string file_;
};

void read_into(const std::string& text, const std::string& file, Document& doc, int depth,
               std::vector<std::string>& warnings);

void include(const Token& what, const std::string& file, Document& doc, int depth,
             std::vector<std::string>& warnings) {
  fs::path p(what.text);
  if (p.is_relative()) p = fs::path(file).parent_path() / p;
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) {
    warnings.push_back(fmt::format(
        "{}:{}: include {} not found: skipped (floorplan and Stage's usual robot types are known "
        "without it)",
        file, what.line, quote_text(what.text, 200)));
    return;
  }
  const std::string canonical = fs::weakly_canonical(p, ec).string();
  if (!doc.included.insert(canonical).second) return;  // read already (or includes itself)
  if (depth >= 16) throw Error(file, what.line, "includes nested more than 16 deep");
  read_into(read_file(p.string()), p.string(), doc, depth + 1, warnings);
}

void read_into(const std::string& text, const std::string& file, Document& doc, int depth,
               std::vector<std::string>& warnings) {
  const std::vector<Token> tokens = tokenize(text, file);
  Parser ps(tokens, file);
  for (;;) {
    const Token& t = ps.next();
    if (t.kind == Tok::End) return;
    if (t.kind != Tok::Word)
      ps.fail(t,
              fmt::format("expected include, define, a model or a setting, found {}", describe(t)));
    if (t.text == "include") {
      const Token& what = ps.expect(Tok::String, "the included file's name in quotes");
      include(what, file, doc, depth, warnings);
    } else if (t.text == "define") {
      const Token& name = ps.expect(Tok::Word, "the defined type's name");
      const Token& parent = ps.expect(Tok::Word, fmt::format("the type '{}' extends", name.text));
      const Token& open =
          ps.expect(Tok::Open, fmt::format("'(' after define {} {}", name.text, parent.text));
      if (name.text == parent.text)
        ps.fail(name, fmt::format("define {} extends itself", name.text));
      Define d{parent.text, {name.text, file, name.line, {}, {}}};
      ps.body(d.body, open);
      doc.defines[name.text] = std::move(d);
    } else if (ps.peek().kind == Tok::Open) {
      const Token& open = ps.next();
      Entity e{t.text, file, t.line, {}, {}};
      ps.body(e, open);
      doc.entities.push_back(std::move(e));
    } else {
      doc.globals.push_back(ps.value(t));
    }
  }
}

// ---- meaning ------------------------------------------------------------------------------------

// Stage's own model types (libstage's model registry).
const std::set<std::string> kBuiltin = {
    "model",   "position", "ranger",       "laser",  "camera",         "fiducial", "blobfinder",
    "gripper", "actuator", "blinkenlight", "bumper", "lightindicator", "sensor",   "block"};
// Types of the include files Stage ships, known when the include is not at hand: robots (derived
// from position) and floorplan (map.inc: a model with boundary 1).
const std::set<std::string> kKnownRobots = {"pioneer_base",
                                            "pioneer2dx",
                                            "pioneer2dx_base",
                                            "pioneer2dx_base_no_sonar",
                                            "pioneer2dx_no_sonar",
                                            "pioneer3dx",
                                            "pioneer3at",
                                            "pioneer2at",
                                            "pioneer2dxbase",
                                            "roomba",
                                            "create",
                                            "erratic",
                                            "p3dx"};
// Clock and program settings: no geometry in them.
const std::set<std::string> kClockSettings = {
    "interval_sim", "interval_real",       "speedup",    "paused",     "threads", "quit_time",
    "show_clock",   "show_clock_interval", "threadpool", "log_timing", "name"};

struct Resolved {
  std::string base;                              ///< the built-in type at the root of the chain
  std::map<std::string, const Property*> props;  ///< the nearest definition of each key
  std::vector<const Entity*> children;           ///< child entities of the chain and the instance
};

// The instance's type through its defines to a built-in type; nullopt when the chain ends in a
// type this reader does not know.
std::optional<Resolved> resolve(const Entity& e, const Document& doc,
                                std::vector<Property>& synthetic) {
  std::vector<const Entity*> bodies{&e};
  std::string type = e.type;
  std::set<std::string> seen;
  while (true) {
    auto d = doc.defines.find(type);
    if (d == doc.defines.end()) break;
    if (!seen.insert(type).second)
      throw Error(e.file, e.line, fmt::format("the defines of type '{}' form a cycle", e.type));
    bodies.push_back(&d->second.body);
    type = d->second.parent;
  }
  Resolved r;
  if (kBuiltin.count(type)) {
    r.base = type;
  } else if (type == "floorplan") {
    r.base = "model";
    synthetic.push_back({"boundary", {{Tok::Word, "1", e.line}}, false, e.line, e.file});
    r.props["boundary"] = &synthetic.back();
  } else if (kKnownRobots.count(type)) {
    r.base = "position";
  } else {
    return std::nullopt;
  }
  // Outermost define first, the instance last: nearer definitions override.
  for (auto it = bodies.rbegin(); it != bodies.rend(); ++it) {
    for (const Property& p : (*it)->props) r.props[p.key] = &p;
    for (const Entity& c : (*it)->children) r.children.push_back(&c);
  }
  return r;
}

double number(const Property& p, std::size_t i) {
  const std::string& s = p.values[i].text;
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (...) {
    used = 0;
  }
  if (used == 0 || used != s.size() || !std::isfinite(v))
    throw Error(p.file, p.values[i].line,
                fmt::format("{}: {} is not a number", p.key, quote_text(s)));
  return v;
}

std::vector<double> numbers(const Property& p, std::size_t lo, std::size_t hi, const char* shape) {
  if (!p.tuple || p.values.size() < lo || p.values.size() > hi)
    throw Error(p.file, p.line, fmt::format("{}: expected {}", p.key, shape));
  std::vector<double> v;
  for (std::size_t i = 0; i < p.values.size(); ++i) v.push_back(number(p, i));
  return v;
}

// pose [x y z a] (Stage 3 and 4; a in degrees) or the older [x y a].
Pose2 pose_of(const Resolved& r) {
  auto it = r.props.find("pose");
  if (it == r.props.end()) return {};
  const auto v = numbers(*it->second, 3, 4, "[x y z a] (m, m, m, degrees) or [x y a]");
  const double a = v.size() == 4 ? v[3] : v[2];
  return {v[0], v[1], wrap_angle(a * std::numbers::pi / 180.0)};
}

// size [x y z] or [x y]; Stage's model default is 0.1 m a side.
std::vector<double> size_of(const Resolved& r) {
  auto it = r.props.find("size");
  if (it == r.props.end()) return {0.1, 0.1, 0.1};
  auto v = numbers(*it->second, 2, 3, "[x y z] or [x y] (m)");
  if (!(v[0] > 0) || !(v[1] > 0))
    throw Error(it->second->file, it->second->line, "size: x and y must be > 0");
  if (v.size() == 2) v.push_back(0.0);
  return v;
}

std::string text_of(const Resolved& r, const std::string& key, const std::string& fallback) {
  auto it = r.props.find(key);
  if (it == r.props.end()) return fallback;
  if (it->second->tuple || it->second->values.size() != 1)
    throw Error(it->second->file, it->second->line, fmt::format("{}: expected one value", key));
  return it->second->values[0].text;
}

bool flag_of(const Resolved& r, const std::string& key, bool fallback) {
  auto it = r.props.find(key);
  if (it == r.props.end()) return fallback;
  const Property& p = *it->second;
  if (p.tuple || p.values.size() != 1)
    throw Error(p.file, p.line, fmt::format("{}: expected 0 or 1", key));
  return number(p, 0) != 0.0;
}

std::vector<OrientedBox> arena_walls(const Arena& a) {
  std::vector<OrientedBox> out;
  const double t = a.wall_thickness, w = a.size_x, h = a.size_y;
  const Vec2 c = a.center;
  const Vec2 centres[] = {{c.x, c.y - h / 2 - t / 2},
                          {c.x, c.y + h / 2 + t / 2},
                          {c.x - w / 2 - t / 2, c.y},
                          {c.x + w / 2 + t / 2, c.y}};
  for (int k = 0; k < 4; ++k) {
    OrientedBox b;
    b.name = fmt::format("boundary{}", k);
    b.center = centres[k];
    b.length = k < 2 ? w + 2 * t : t;
    b.thickness = k < 2 ? t : h;
    b.surface.height_m = a.wall_height;
    out.push_back(b);
  }
  return out;
}

}  // namespace

World parse_stage_world(const std::string& text, const std::string& name, const StageOptions& opt,
                        std::vector<std::string>& warnings) {
  Document doc;
  std::error_code ec;
  doc.included.insert(fs::weakly_canonical(fs::path(name), ec).string());
  read_into(text, name, doc, 0, warnings);

  World w;
  w.source_path = name;
  w.name = fs::path(name).stem().string();
  for (const Property& g : doc.globals) {
    if (g.key == "resolution")
      warnings.push_back(fmt::format(
          "{}:{}: resolution (Stage's ray-trace grid) ignored: swarmmap traces rays exactly",
          g.file, g.line));
    else if (!kClockSettings.count(g.key))
      warnings.push_back(fmt::format("{}:{}: setting '{}' is not understood: skipped", g.file,
                                     g.line, escape_text(g.key)));
  }
  std::vector<Property> synthetic;
  synthetic.reserve(doc.entities.size());  // pointers into it stay valid
  std::map<std::string, int> robot_lines;
  std::map<std::string, int> unnamed;
  int floorplans = 0;
  for (const Entity& e : doc.entities) {
    if (e.type == "window") {
      warnings.push_back(fmt::format("{}:{}: window (Stage's GUI view) ignored", e.file, e.line));
      continue;
    }
    const auto r = resolve(e, doc, synthetic);
    if (!r) {
      warnings.push_back(fmt::format(
          "{}:{}: model type '{}' is not understood (no define of it was read): skipped", e.file,
          e.line, escape_text(e.type)));
      continue;
    }
    if (r->base == "position") {
      const std::string label =
          text_of(*r, "name", fmt::format("{}:{}", e.type, unnamed[e.type]++));
      if (!is_valid_utf8(label))
        throw Error(e.file, e.line, fmt::format("name {} is not UTF-8", quote_text(label)));
      if (auto [it, fresh] = robot_lines.emplace(label, e.line); !fresh)
        throw Error(e.file, e.line,
                    fmt::format("robot name {} used twice (first at line {})", quote_text(label),
                                it->second));
      w.starts.push_back({label, {pose_of(*r)}});
      continue;
    }
    if (r->base != "model") {
      warnings.push_back(
          fmt::format("{}:{}: {} '{}' at the top level is a device, not an "
                      "obstacle: skipped",
                      e.file, e.line, r->base, escape_text(e.type)));
      continue;
    }
    const Pose2 pose = pose_of(*r);
    const std::vector<double> size = size_of(*r);
    const double height = size[2] > 0 ? size[2] : opt.obstacle_height_m;
    if (!r->children.empty())
      warnings.push_back(fmt::format("{}:{}: the models inside '{}' are not read: skipped", e.file,
                                     e.line, escape_text(e.type)));
    if (auto bm = r->props.find("bitmap"); bm != r->props.end()) {
      const Property& p = *bm->second;
      if (p.tuple || p.values.size() != 1)
        throw Error(p.file, p.line, "bitmap: expected the picture's file name");
      fs::path image(p.values[0].text);
      if (image.is_relative()) image = fs::path(p.file).parent_path() / image;
      if (!fs::is_regular_file(image, ec))
        throw Error(p.file, p.line,
                    fmt::format("bitmap {} does not exist", quote_text(image.string(), 200)));
      BitmapOptions bo;
      bo.width_m = size[0];
      bo.height_m = size[1];
      bo.center = pose.position;
      bo.yaw_rad = pose.yaw;
      bo.obstacle_height_m = height;
      bo.boundary = flag_of(*r, "boundary", false);
      World f = load_bitmap_world(image.string(), bo, &warnings);
      if (floorplans++ == 0) {
        w.boxes = std::move(f.boxes);
        w.walls = std::move(f.walls);
        w.arena = f.arena;
        w.source_grid = std::move(f.source_grid);
      } else {
        // Only one exact grid and one arena: later pictures add their boxes and walls.
        if (w.source_grid)
          warnings.push_back(fmt::format(
              "{}:{}: a second bitmap model: the worlds' exact grid is not kept", e.file, e.line));
        w.source_grid.reset();
        if (w.arena) {
          for (auto& b : arena_walls(*w.arena)) w.walls.push_back(b);
          w.arena.reset();
        }
        if (f.arena)
          for (auto& b : arena_walls(*f.arena)) w.walls.push_back(b);
        const std::string prefix = fmt::format("{}#{}/", e.type, floorplans);
        for (auto& b : f.boxes) {
          b.name = prefix + b.name;
          w.boxes.push_back(std::move(b));
        }
        for (auto& b : f.walls) {
          b.name = prefix + b.name;
          w.walls.push_back(std::move(b));
        }
      }
      continue;
    }
    if (!flag_of(*r, "obstacle_return", true)) continue;  // not a body in Stage either
    OrientedBox b;
    b.name = text_of(*r, "name", fmt::format("{}:{}", e.type, unnamed[e.type]++));
    b.center = pose.position;
    b.yaw = pose.yaw;
    b.length = size[0];
    b.thickness = size[1];
    b.surface.height_m = height;
    b.source_line = e.line;
    w.boxes.push_back(std::move(b));
  }
  if (w.starts.size() > 1 && !w.find_start("robots")) {
    StartSet all{"robots", {}};
    for (const auto& s : w.starts) all.poses.push_back(s.poses[0]);
    w.starts.push_back(std::move(all));
  }
  return w;
}

World load_stage_world(const std::string& path, const StageOptions& opt,
                       std::vector<std::string>& warnings) {
  return parse_stage_world(read_file(path), path, opt, warnings);
}

}  // namespace swarmmap::world
