#include "world/wbt_fields.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"
#include "core/text.hpp"

namespace swarmmap::world::wbt {
namespace {
const Value* find(const Node& n, const std::string& field) {
  const Field* f = n.field(field);
  return f ? &f->value : nullptr;
}
Error bad(const Node& n, const std::string& field, const Value& v, const std::string& path,
          const std::string& what) {
  return Error(path, v.line,
               fmt::format("{} field {}: {}", escape_text(n.type), quote_text(field), what));
}
}  // namespace

double number(const Node& n, const std::string& field, double fallback, const std::string& path) {
  const Value* v = find(n, field);
  if (!v) return fallback;
  if (v->numbers.size() != 1 || !v->strings.empty() || !v->nodes.empty())
    throw bad(n, field, *v, path, "expected one number");
  if (!std::isfinite(v->numbers[0])) throw bad(n, field, *v, path, "expected a finite number");
  return v->numbers[0];
}

int integer(const Node& n, const std::string& field, int fallback, const std::string& path) {
  const double d = number(n, field, fallback, path);
  if (d != std::floor(d) || std::abs(d) > 1e9)
    throw bad(n, field, *find(n, field), path, fmt::format("expected an integer, got {}", d));
  return static_cast<int>(d);
}

bool boolean(const Node& n, const std::string& field, bool fallback, const std::string& path) {
  const Value* v = find(n, field);
  if (!v) return fallback;
  if (v->bools.size() != 1) throw bad(n, field, *v, path, "expected TRUE or FALSE");
  return v->bools[0];
}

std::string string(const Node& n, const std::string& field, const std::string& fallback,
                   const std::string& path) {
  const Value* v = find(n, field);
  if (!v) return fallback;
  if (v->strings.size() != 1) throw bad(n, field, *v, path, "expected one string");
  return v->strings[0];
}

Vec3 vec3(const Node& n, const std::string& field, Vec3 fallback, const std::string& path) {
  const Value* v = find(n, field);
  if (!v) return fallback;
  if (v->numbers.size() != 3 || !v->strings.empty() || !v->nodes.empty())
    throw bad(n, field, *v, path, fmt::format("expected 3 numbers, got {}", v->numbers.size()));
  for (double d : v->numbers)
    if (!std::isfinite(d)) throw bad(n, field, *v, path, "expected finite numbers");
  return {v->numbers[0], v->numbers[1], v->numbers[2]};
}

std::vector<double> numbers(const Node& n, const std::string& field, const std::string& path) {
  const Value* v = find(n, field);
  if (!v) return {};
  if (!v->strings.empty() || !v->nodes.empty()) throw bad(n, field, *v, path, "expected numbers");
  return v->numbers;
}

const Node* child(const Node& n, const std::string& field) {
  const Value* v = find(n, field);
  if (!v || v->is_null || v->nodes.empty()) return nullptr;
  return v->nodes[0].get();
}

std::vector<const Node*> children(const Node& n, const std::string& field) {
  std::vector<const Node*> out;
  if (const Value* v = find(n, field))
    for (const auto& c : v->nodes) out.push_back(c.get());
  return out;
}

Affine3 local_transform(const Node& n, const std::string& path) {
  const Vec3 t = vec3(n, "translation", {0, 0, 0}, path);
  Affine3 a = Affine3::translation(t);
  if (const Value* v = find(n, "rotation")) {
    if (v->numbers.size() != 4 || !v->strings.empty())
      throw bad(n, "rotation", *v, path,
                fmt::format("expected 4 numbers (axis x y z, angle), got {}", v->numbers.size()));
    Vec3 axis{v->numbers[0], v->numbers[1], v->numbers[2]};
    const double len = axis.norm();
    if (!(len > 0) || !std::isfinite(len) || !std::isfinite(v->numbers[3]))
      throw bad(n, "rotation", *v, path, "rotation axis must be a non-zero vector");
    a = a * Affine3::rotation(axis * (1 / len), v->numbers[3]);
  }
  if (find(n, "scale")) {
    const Vec3 s = vec3(n, "scale", {1, 1, 1}, path);
    if (s.x == 0 || s.y == 0 || s.z == 0)
      throw bad(n, "scale", *find(n, "scale"), path, "scale must be non-zero");
    a = a * Affine3::scale(s);
  }
  return a;
}

std::string describe(const Node& n) {
  std::string s = n.type;
  for (const auto& f : n.fields)
    if (f.name == "name" && f.value.strings.size() == 1)
      s += fmt::format(" {}", quote_text(f.value.strings[0]));
  if (!n.def_name.empty()) s += " (DEF " + n.def_name + ")";
  return s + fmt::format(" at line {}", n.line);
}

}  // namespace swarmmap::world::wbt
