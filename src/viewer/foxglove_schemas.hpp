// JSON Schemas (draft-07) of the Foxglove message types the viewer publishes, written for
// swarmmap from the field lists of Foxglove's schema documentation: foxglove.Grid,
// foxglove.FrameTransform, foxglove.PoseInFrame, foxglove.SceneUpdate (line and cube primitives),
// foxglove.LaserScan and foxglove.Log. Each schema lists the fields swarmmap always sends as
// required, so a validator catches a message that lost one. Times are {sec, nsec}; lengths in m.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace swarmmap::viewer {

nlohmann::json grid_schema();
nlohmann::json frame_transform_schema();
nlohmann::json pose_in_frame_schema();
nlohmann::json scene_update_schema();
nlohmann::json laser_scan_schema();
nlohmann::json log_schema();

/// The schema of a Foxglove schema name above ("foxglove.Grid", ...); throws std::out_of_range
/// for any other name.
nlohmann::json schema_for(const std::string& schema_name);

}  // namespace swarmmap::viewer
