#include "viewer/run_topics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "core/error.hpp"
#include "viewer/foxglove_schemas.hpp"
#include "world/scratch_dir.hpp"

namespace swarmmap::viewer {
namespace {

constexpr const char* kHeader =
    "t_s,robot,true_x_m,true_y_m,true_yaw_rad,est_x_m,est_y_m,est_yaw_rad,gps_x_m,gps_y_m\n";

TEST(RunTopics, ReadsRobotsChannelsAndInterpolatesPoses) {
  world::ScratchDir d("viewer-topics");
  d.write("trajectory.csv", std::string(kHeader) +
                                "0.000000,a,0.0,0.0,3.0,0.1,0.0,3.0,,\n"
                                "0.000000,b,5.0,5.0,0.0,5.0,5.0,0.0,,\n"
                                "1.000000,a,1.0,2.0,-3.0,1.1,2.0,-3.0,,\n"
                                "1.000000,b,5.0,6.0,1.0,5.0,6.0,1.0,,\n");
  d.write("events.jsonl",
          "{\"t_s\":0.5,\"robot\":\"a\",\"kind\":\"collision\",\"detail\":\"wall\"}\n"
          "{\"t_s\":0.25,\"robot\":\"b\",\"kind\":\"node\",\"detail\":\"turn\"}\n");
  const RunTopics t = RunTopics::load(d.path(""));
  ASSERT_EQ(t.robots(), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(t.end_ns(), 1000000000);
  std::vector<std::string> topics;
  for (const Channel& c : t.channels()) topics.push_back(c.topic);
  EXPECT_EQ(topics,
            (std::vector<std::string>{"/events", "/a/tf", "/a/true_pose", "/a/estimated_pose",
                                      "/b/tf", "/b/true_pose", "/b/estimated_pose"}));
  // Halfway: positions linear; the yaw from 3.0 to -3.0 goes the short way, through pi.
  const PoseSample p = t.pose_at(0, 0.5);
  EXPECT_DOUBLE_EQ(p.true_x, 0.5);
  EXPECT_DOUBLE_EQ(p.true_y, 1.0);
  EXPECT_DOUBLE_EQ(p.est_x, 0.6);
  EXPECT_NEAR(std::abs(p.true_yaw), std::numbers::pi, 1e-12);
  // At a sample and beyond the ends: the sample itself.
  EXPECT_DOUBLE_EQ(t.pose_at(1, 1.0).true_y, 6.0);
  EXPECT_DOUBLE_EQ(t.pose_at(1, 7.0).true_yaw, 1.0);
  EXPECT_DOUBLE_EQ(t.pose_at(0, -1.0).true_x, 0.0);

  // The pose channel's message at 0.5 s, and the log in time order with its levels.
  const auto m = nlohmann::json::parse(*t.state_at(3, 500000000));
  EXPECT_DOUBLE_EQ(m["pose"]["position"]["x"].get<double>(), 0.5);
  EXPECT_EQ(m["timestamp"]["nsec"].get<int>(), 500000000);
  const auto log = t.between(1, -1, t.end_ns());
  ASSERT_EQ(log.size(), 2u);
  EXPECT_EQ(log[0]->t_ns, 250000000);
  EXPECT_EQ(nlohmann::json::parse(*log[1]->json)["level"].get<int>(), 3);  // a collision: warning
  EXPECT_EQ(nlohmann::json::parse(*log[1]->json)["message"].get<std::string>(), "collision: wall");
  EXPECT_EQ(t.between(1, 250000000, 400000000).size(), 0u);
  EXPECT_EQ(t.state_at(1, 0), nullptr);  // no event yet at t = 0
  EXPECT_NE(t.state_at(1, 300000000), nullptr);
}

TEST(RunTopics, MalformedFilesNameTheFileAndLine) {
  world::ScratchDir d("viewer-bad");
  d.write("trajectory.csv", std::string(kHeader) + "0.0,a,1,2,3,4,5,6,,\n0.1,a,1,x,3,4,5,6,,\n");
  try {
    (void)RunTopics::load(d.path(""));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(e.file().find("trajectory.csv"), std::string::npos);
  }
  world::ScratchDir e("viewer-empty");
  EXPECT_THROW((void)RunTopics::load(e.path("")), Error);  // no trajectory.csv
  EXPECT_THROW((void)RunTopics::load(e.path("missing")), Error);
}

// Live mode: records in, the same topics out as replay makes them; the topology is drawn
// between where the robots are at the clock's time.
TEST(RunTopics, LiveIngestBuildsTopicsAsRecordsCome) {
  LiveSetup setup;
  setup.name = "live";
  setup.robots = {"a", "b"};
  setup.topology = true;
  setup.team = true;
  setup.frontiers = {true, false};
  RunTopics t = RunTopics::live(setup);
  EXPECT_TRUE(t.is_live());
  std::vector<std::string> topics;
  for (const Channel& c : t.channels()) topics.push_back(c.topic);
  EXPECT_EQ(topics, (std::vector<std::string>{"/team/map", "/team/topology", "/events", "/a/tf",
                                              "/a/true_pose", "/a/estimated_pose", "/a/route",
                                              "/a/rays", "/a/frontiers", "/b/tf", "/b/true_pose",
                                              "/b/estimated_pose", "/b/route", "/b/rays"}));
  auto id = [&](const std::string& topic) {
    for (const Channel& c : t.channels())
      if (c.topic == topic) return c.id;
    return -1;
  };
  EXPECT_EQ(t.state_at(id("/team/topology"), 0), nullptr);  // nothing received yet
  t.ingest(R"({"t_s":0.0,"robot":"","kind":"topology","nodes":["a","b","fusion"],)"
           R"("fusion":[1.0,1.0],"links":[[0,1],[1,2]]})");
  t.ingest(R"({"t_s":0.0,"robot":"a","kind":"pose","pose":[0,0,0,0,0,0]})");
  t.ingest(R"({"t_s":0.0,"robot":"b","kind":"pose","pose":[2,0,0,2,0,0]})");
  t.ingest(R"({"t_s":1.0,"robot":"a","kind":"pose","pose":[0,2,1,0.1,2,1]})");
  t.ingest(R"({"t_s":1.0,"robot":"b","kind":"pose","pose":[2,2,0,2,2,0]})");
  t.ingest(R"({"t_s":1.0,"robot":"a","kind":"event","event":"collision","detail":"wall",)"
           R"("line":7,"x_m":0,"y_m":0})");
  t.ingest(
      R"({"t_s":1.0,"robot":"a","kind":"frontiers","cell_m":0.05,"goal":[0.5,0.5],)"
      R"("frontiers":[{"status":"chosen","centroid":[0.5,0.5],"cells":[[0.5,0.5],[0.55,0.5]]},)"
      R"({"status":"unreachable","centroid":[3,3],"cells":[[3,3]]}]})");
  EXPECT_EQ(t.end_ns(), 1000000000);
  // At 0.5 s: a halfway between (0, 0) and (0, 2), b between (2, 0) and (2, 2); links a-b and
  // b-fusion.
  const auto topo = nlohmann::json::parse(*t.state_at(id("/team/topology"), 500000000));
  const auto& pts = topo["entities"][0]["lines"][0]["points"];
  ASSERT_EQ(pts.size(), 4u);
  EXPECT_DOUBLE_EQ(pts[0]["x"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(pts[0]["y"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(pts[1]["x"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(pts[3]["x"].get<double>(), 1.0);  // the fusion node
  EXPECT_EQ(topo["entities"][0]["metadata"][0]["value"], "a-b b-fusion");
  EXPECT_DOUBLE_EQ(t.pose_at(0, 0.5).est_x, 0.05);
  const auto log = t.between(id("/events"), -1, t.end_ns());
  ASSERT_EQ(log.size(), 1u);
  const auto ev = nlohmann::json::parse(*log[0]->json);
  EXPECT_EQ(ev["message"], "collision: wall");
  EXPECT_EQ(ev["line"], 7);
  EXPECT_EQ(ev["level"], 3);
  // Frontiers: delete all, one entity per frontier (cells as cubes), and the goal.
  const auto fr = nlohmann::json::parse(*t.state_at(id("/a/frontiers"), t.end_ns()));
  EXPECT_EQ(fr["deletions"][0]["type"], 1);
  ASSERT_EQ(fr["entities"].size(), 3u);
  EXPECT_EQ(fr["entities"][0]["cubes"].size(), 2u);
  EXPECT_DOUBLE_EQ(fr["entities"][0]["cubes"][1]["pose"]["position"]["x"].get<double>(), 0.55);
  EXPECT_EQ(fr["entities"][0]["metadata"][0]["value"], "chosen");
  EXPECT_EQ(fr["entities"][1]["metadata"][0]["value"], "unreachable");
  EXPECT_EQ(fr["entities"][2]["id"], "a/goal");
  // A malformed record names where it came from.
  EXPECT_THROW(t.ingest(R"({"t_s":1.0,"robot":"zz","kind":"pose","pose":[0,0,0,0,0,0]})"), Error);
  EXPECT_THROW(t.ingest("not json"), Error);
}

// The JSON Schema keywords foxglove_schemas.cpp uses (type, properties, required, items,
// minimum, maximum): every failure, with its path.
void validate(const nlohmann::json& schema, const nlohmann::json& v, const std::string& at,
              std::vector<std::string>& errors) {
  if (schema.contains("type")) {
    const std::string t = schema["type"];
    const bool ok = t == "object"    ? v.is_object()
                    : t == "array"   ? v.is_array()
                    : t == "string"  ? v.is_string()
                    : t == "integer" ? v.is_number_integer()
                    : t == "number"  ? v.is_number()
                    : t == "boolean" ? v.is_boolean()
                                     : false;
    if (!ok) {
      errors.push_back(at + ": not " + t);
      return;
    }
  }
  if (schema.contains("minimum") && v.get<double>() < schema["minimum"].get<double>())
    errors.push_back(at + ": below its minimum");
  if (schema.contains("maximum") && v.get<double>() > schema["maximum"].get<double>())
    errors.push_back(at + ": above its maximum");
  if (schema.contains("required"))
    for (const auto& k : schema["required"])
      if (!v.contains(k.get<std::string>())) errors.push_back(at + ": no " + k.get<std::string>());
  if (schema.contains("properties"))
    for (const auto& [k, sub] : schema["properties"].items())
      if (v.contains(k)) validate(sub, v[k], at + "." + k, errors);
  if (schema.contains("items"))
    for (std::size_t i = 0; i < v.size(); ++i)
      validate(schema["items"], v[i], at + "[" + std::to_string(i) + "]", errors);
}

std::string unbase64(const std::string& s) {
  static const std::string kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  unsigned v = 0;
  int bits = 0;
  for (const char c : s) {
    if (c == '=') break;
    v = (v << 6) | static_cast<unsigned>(kAlphabet.find(c));
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((v >> bits) & 0xff);
    }
  }
  return out;
}

// An occupancy-grid robot's `grid` record: /<robot>/grid, a foxglove.Grid that validates, with
// the record's cells as int8 (-1 unknown, 0 free, 100 occupied), live and from a run directory.
TEST(RunTopics, GridRecordsBecomeAValidFoxgloveGrid) {
  const std::string rec =
      R"({"t_s":2.0,"robot":"a","kind":"grid","cell_m":0.025,"origin":[-1.0,0.5],)"
      R"("width":3,"height":2,"rle":"u2f3o1"})";
  auto check = [](const RunTopics& t) {
    int id = -1;
    for (const Channel& c : t.channels())
      if (c.topic == "/a/grid") {
        id = c.id;
        EXPECT_EQ(c.schema_name, "foxglove.Grid");
      }
    ASSERT_NE(id, -1);
    EXPECT_EQ(t.state_at(id, 1999999999), nullptr);
    const auto m = nlohmann::json::parse(*t.state_at(id, 2000000000));
    std::vector<std::string> errors;
    validate(grid_schema(), m, "grid", errors);
    EXPECT_TRUE(errors.empty()) << errors.front();
    auto broken = m;  // the validator does catch a grid that lost a field or has a bad one
    broken.erase("data");
    broken["column_count"] = -3;
    validate(grid_schema(), broken, "grid", errors);
    EXPECT_EQ(errors,
              (std::vector<std::string>{"grid: no data", "grid.column_count: below its minimum"}));
    EXPECT_EQ(m["column_count"], 3);
    EXPECT_EQ(m["row_stride"], 3);
    EXPECT_EQ(m["frame_id"], "world");
    EXPECT_DOUBLE_EQ(m["cell_size"]["x"].get<double>(), 0.025);
    EXPECT_DOUBLE_EQ(m["pose"]["position"]["x"].get<double>(), -1.0);
    EXPECT_DOUBLE_EQ(m["pose"]["position"]["y"].get<double>(), 0.5);
    EXPECT_EQ(m["fields"][0]["type"], 2);  // INT8
    EXPECT_EQ(unbase64(m["data"]), std::string("\xff\xff\x00\x00\x00\x64", 6));
  };
  LiveSetup setup;
  setup.robots = {"a", "b"};
  setup.grids = {true, false};
  RunTopics live = RunTopics::live(setup);
  int grids = 0;
  for (const Channel& c : live.channels()) grids += c.topic.ends_with("/grid");
  EXPECT_EQ(grids, 1);
  live.ingest(rec);
  check(live);

  world::ScratchDir d("viewer-grid");
  d.write("trajectory.csv", std::string(kHeader) + "0.0,a,0,0,0,0,0,0,,\n2.0,a,1,0,0,1,0,0,,\n");
  d.write("viewer.jsonl", rec + "\n");
  check(RunTopics::load(d.path("")));

  // Runs that do not add up to width x height, or other letters, are errors.
  for (const char* bad : {"u2f3", "u2f3o2", "u2x3o1", "u0f5o1", "f"}) {
    std::string b = rec;
    b.replace(b.find("u2f3o1"), 6, bad);
    EXPECT_THROW(live.ingest(b), Error) << bad;
  }
}

TEST(Base64, KnownVectors) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64(std::string("\xff\x00\x64", 3)), "/wBk");
}

}  // namespace
}  // namespace swarmmap::viewer
