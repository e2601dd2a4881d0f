// Typed access to the fields of parsed Webots nodes, with the defaults of the Webots reference
// manual (R2023a) supplied by the caller, and the conventions of the file's Webots version.
// A field with the wrong number or kind of values is an Error at its line.
#pragma once

#include <string>
#include <vector>

#include "world/affine3.hpp"
#include "world/wbt_parser.hpp"

namespace swarmmap::world::wbt {

/// How to read geometry of a given file: before R2022a worlds were y-up ("NUE") and Cylinder,
/// Capsule and the floor of RectangleArena lay along the local y axis; since then z is up.
struct Conventions {
  std::string path;
  bool nue = false;            ///< coordinateSystem "NUE": x north, y up, z east
  bool y_up_geometry = false;  ///< file older than R2022a: cylinder axes along local y
  /// Local "up" axis index of geometry (1 = y, 2 = z).
  int up_axis() const { return y_up_geometry ? 1 : 2; }
};

double number(const Node& n, const std::string& field, double fallback, const std::string& path);
int integer(const Node& n, const std::string& field, int fallback, const std::string& path);
bool boolean(const Node& n, const std::string& field, bool fallback, const std::string& path);
std::string string(const Node& n, const std::string& field, const std::string& fallback,
                   const std::string& path);
Vec3 vec3(const Node& n, const std::string& field, Vec3 fallback, const std::string& path);
/// All numbers of a field (for lookupTable), empty when absent.
std::vector<double> numbers(const Node& n, const std::string& field, const std::string& path);
/// The single node of an SFNode field, or nullptr when absent or NULL.
const Node* child(const Node& n, const std::string& field);
/// The nodes of an MFNode field ("children", "device"), empty when absent.
std::vector<const Node*> children(const Node& n, const std::string& field);

/// T(translation) R(rotation) S(scale) of a Transform, Solid, Pose or PROTO node; an Error when
/// the rotation axis is zero.
Affine3 local_transform(const Node& n, const std::string& path);

/// "Type 'name' (line N)" for warnings.
std::string describe(const Node& n);

}  // namespace swarmmap::world::wbt
