// 2D footprints of Webots geometry nodes (Box, Cylinder, Sphere, Capsule), as seen from above
// after a full 3D transform: a vertical box is an OrientedBox, an upright cylinder, a sphere or
// a capsule a Disc, and a tilted shape the convex hull of its projection (with a warning).
#pragma once

#include <string>
#include <vector>

#include "world/affine3.hpp"
#include "world/wbt_fields.hpp"
#include "world/world.hpp"

namespace swarmmap::world::wbt {

struct Footprint {
  enum class Kind { Box, Disc, Polygon } kind = Kind::Box;
  OrientedBox box;
  Disc disc;
  Polygon polygon;
  double top_z = 0.0;     ///< m, highest point
  double bottom_z = 0.0;  ///< m, lowest point
  int line = 0;           ///< line of the geometry node
};

/// Walks a boundingObject (a geometry, a Shape, or Transform/Pose/Group of them) placed by
/// `world_from_node`, appending the footprints; what it cannot represent is warned about.
void collect_bounding(const Node& n, const Affine3& world_from_node, const Conventions& conv,
                      std::vector<Footprint>& out, std::vector<std::string>& warnings);

/// "file:line: text".
std::string warning_at(const Conventions& conv, int line, const std::string& text);

}  // namespace swarmmap::world::wbt
