#include "viewer/foxglove_schemas.hpp"

#include <stdexcept>

namespace swarmmap::viewer {

using nlohmann::json;

namespace {

json object(json properties, json required) {
  return {
      {"type", "object"}, {"properties", std::move(properties)}, {"required", std::move(required)}};
}

json number() {
  return {{"type", "number"}};
}

json time() {
  return object({{"sec", {{"type", "integer"}, {"minimum", 0}}},
                 {"nsec", {{"type", "integer"}, {"minimum", 0}, {"maximum", 999999999}}}},
                {"sec", "nsec"});
}

json vector3() {
  return object({{"x", number()}, {"y", number()}, {"z", number()}}, {"x", "y", "z"});
}

json quaternion() {
  return object({{"x", number()}, {"y", number()}, {"z", number()}, {"w", number()}},
                {"x", "y", "z", "w"});
}

json pose() {
  return object({{"position", vector3()}, {"orientation", quaternion()}},
                {"position", "orientation"});
}

json color() {
  json c = object({{"r", number()}, {"g", number()}, {"b", number()}, {"a", number()}},
                  {"r", "g", "b", "a"});
  for (const char* k : {"r", "g", "b", "a"}) {
    c["properties"][k]["minimum"] = 0;
    c["properties"][k]["maximum"] = 1;
  }
  return c;
}

json titled(const char* title, json schema) {
  schema["title"] = title;
  schema["$schema"] = "http://json-schema.org/draft-07/schema#";
  return schema;
}

}  // namespace

json grid_schema() {
  // NumericType: 1 = UINT8, 2 = INT8, ... 8 = FLOAT64.
  const json field = object({{"name", {{"type", "string"}}},
                             {"offset", {{"type", "integer"}, {"minimum", 0}}},
                             {"type", {{"type", "integer"}, {"minimum", 1}, {"maximum", 8}}}},
                            {"name", "offset", "type"});
  return titled("foxglove.Grid",
                object({{"timestamp", time()},
                        {"frame_id", {{"type", "string"}}},
                        {"pose", pose()},
                        {"column_count", {{"type", "integer"}, {"minimum", 0}}},
                        {"cell_size", object({{"x", number()}, {"y", number()}}, {"x", "y"})},
                        {"row_stride", {{"type", "integer"}, {"minimum", 0}}},
                        {"cell_stride", {{"type", "integer"}, {"minimum", 0}}},
                        {"fields", {{"type", "array"}, {"items", field}}},
                        {"data", {{"type", "string"}, {"contentEncoding", "base64"}}}},
                       {"timestamp", "frame_id", "pose", "column_count", "cell_size", "row_stride",
                        "cell_stride", "fields", "data"}));
}

json frame_transform_schema() {
  return titled("foxglove.FrameTransform", object({{"timestamp", time()},
                                                   {"parent_frame_id", {{"type", "string"}}},
                                                   {"child_frame_id", {{"type", "string"}}},
                                                   {"translation", vector3()},
                                                   {"rotation", quaternion()}},
                                                  {"timestamp", "parent_frame_id", "child_frame_id",
                                                   "translation", "rotation"}));
}

json pose_in_frame_schema() {
  return titled(
      "foxglove.PoseInFrame",
      object({{"timestamp", time()}, {"frame_id", {{"type", "string"}}}, {"pose", pose()}},
             {"timestamp", "frame_id", "pose"}));
}

json scene_update_schema() {
  // LineType: 0 = LINE_STRIP, 1 = LINE_LOOP, 2 = LINE_LIST.
  const json line = object({{"type", {{"type", "integer"}, {"minimum", 0}, {"maximum", 2}}},
                            {"pose", pose()},
                            {"thickness", {{"type", "number"}, {"minimum", 0}}},
                            {"scale_invariant", {{"type", "boolean"}}},
                            {"points", {{"type", "array"}, {"items", vector3()}}},
                            {"color", color()},
                            {"colors", {{"type", "array"}, {"items", color()}}},
                            {"indices", {{"type", "array"}, {"items", {{"type", "integer"}}}}}},
                           {"type", "pose", "thickness", "scale_invariant", "points", "color"});
  const json cube = object({{"pose", pose()}, {"size", vector3()}, {"color", color()}},
                           {"pose", "size", "color"});
  const json entity = object({{"timestamp", time()},
                              {"frame_id", {{"type", "string"}}},
                              {"id", {{"type", "string"}}},
                              {"lifetime", time()},
                              {"frame_locked", {{"type", "boolean"}}},
                              {"metadata", {{"type", "array"}}},
                              {"lines", {{"type", "array"}, {"items", line}}},
                              {"cubes", {{"type", "array"}, {"items", cube}}}},
                             {"timestamp", "frame_id", "id", "lines"});
  const json deletion = object({{"timestamp", time()},
                                {"type", {{"type", "integer"}, {"minimum", 0}, {"maximum", 1}}},
                                {"id", {{"type", "string"}}}},
                               {"timestamp", "type", "id"});
  return titled("foxglove.SceneUpdate",
                object({{"deletions", {{"type", "array"}, {"items", deletion}}},
                        {"entities", {{"type", "array"}, {"items", entity}}}},
                       {"deletions", "entities"}));
}

json laser_scan_schema() {
  return titled("foxglove.LaserScan",
                object({{"timestamp", time()},
                        {"frame_id", {{"type", "string"}}},
                        {"pose", pose()},
                        {"start_angle", number()},
                        {"end_angle", number()},
                        {"ranges", {{"type", "array"}, {"items", number()}}},
                        {"intensities", {{"type", "array"}, {"items", number()}}}},
                       {"timestamp", "frame_id", "pose", "start_angle", "end_angle", "ranges",
                        "intensities"}));
}

json log_schema() {
  // Level: 0 = UNKNOWN, 1 = DEBUG, 2 = INFO, 3 = WARNING, 4 = ERROR, 5 = FATAL.
  return titled("foxglove.Log",
                object({{"timestamp", time()},
                        {"level", {{"type", "integer"}, {"minimum", 0}, {"maximum", 5}}},
                        {"message", {{"type", "string"}}},
                        {"name", {{"type", "string"}}},
                        {"file", {{"type", "string"}}},
                        {"line", {{"type", "integer"}, {"minimum", 0}}}},
                       {"timestamp", "level", "message", "name", "file", "line"}));
}

json schema_for(const std::string& name) {
  if (name == "foxglove.Grid") return grid_schema();
  if (name == "foxglove.FrameTransform") return frame_transform_schema();
  if (name == "foxglove.PoseInFrame") return pose_in_frame_schema();
  if (name == "foxglove.SceneUpdate") return scene_update_schema();
  if (name == "foxglove.LaserScan") return laser_scan_schema();
  if (name == "foxglove.Log") return log_schema();
  throw std::out_of_range("no schema for " + name);
}

}  // namespace swarmmap::viewer
