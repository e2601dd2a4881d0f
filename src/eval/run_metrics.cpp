#include "eval/run_metrics.hpp"

namespace swarmmap::eval {

nlohmann::json to_json(const RunMetrics& m, bool with_nodes) {
  nlohmann::json j;
  j["sim_time_s"] = m.sim_time_s;
  j["wall_time_s"] = m.wall_time_s;
  j["real_time_factor"] = m.real_time_factor;
  j["robots"] = nlohmann::json::array();
  for (const RobotMetrics& r : m.robots) {
    nlohmann::json jr;
    jr["name"] = r.name;
    jr["distance_m"] = r.distance_m;
    jr["nodes"] = r.nodes;
    jr["collisions"] = r.collisions;
    jr["collision_contacts"] = r.collision_contacts;
    jr["grazes"] = r.grazes;
    jr["crashes"] = r.crashes;
    jr["sections_entered"] = nlohmann::json::array();
    for (const SectionEntry& s : r.sections_entered)
      jr["sections_entered"].push_back(
          {{"section", s.section}, {"first_entry_s", s.first_entry_s}});
    jr["thesis_error_pct_max"] = r.thesis_error_pct_max;
    jr["position_error_m_max"] = r.position_error_m_max;
    jr["position_error_m_final"] = r.position_error_m_final;
    jr["drift_pct"] = r.drift_pct;
    jr["ate_rmse_m"] = r.ate_rmse_m;
    jr["rpe_m_per_m"] = r.rpe_m_per_m ? nlohmann::json(*r.rpe_m_per_m) : nlohmann::json(nullptr);
    jr["rpe_rad_per_m"] =
        r.rpe_rad_per_m ? nlohmann::json(*r.rpe_rad_per_m) : nlohmann::json(nullptr);
    jr["dithering_s"] = r.dithering_s;
    jr["dithering_episodes"] = r.dithering_episodes;
    if (r.navigation) {
      const NavigationMetrics& n = *r.navigation;
      jr["goal_reached"] = n.goal_reached;
      jr["time_to_goal_s"] =
          n.time_to_goal_s ? nlohmann::json(*n.time_to_goal_s) : nlohmann::json(nullptr);
      jr["route_length_m"] = n.route_length_m;
      jr["driven_length_m"] = n.driven_length_m;
      jr["tracking_rmse_m"] = n.tracking_rmse_m;
      jr["tracking_max_m"] = n.tracking_max_m;
      jr["collisions_following"] = n.collisions_following;
      jr["robot_collisions_following"] = n.robot_collisions_following;
      jr["replans"] = n.replans;
      jr["end_reason"] = n.end_reason;
      jr["final_goal_distance_m"] = n.final_goal_distance_m;
      jr["merged_map"] = n.merged_map;
    }
    if (r.scan_to_map) {
      const ScanToMapMetrics& s = *r.scan_to_map;
      jr["scan_to_map"] = {{"windows", s.windows},
                           {"accepted", s.accepted},
                           {"few_returns", s.few_returns},
                           {"no_map", s.no_map},
                           {"poor_score", s.poor_score},
                           {"degenerate", s.degenerate},
                           {"gated", s.gated},
                           {"mean_returns", s.mean_returns},
                           {"mean_constrained", s.mean_constrained},
                           {"mean_innovation_m", s.mean_innovation_m}};
    }
    if (with_nodes) {
      jr["node_series"] = nlohmann::json::array();
      for (const NodeMetrics& n : r.node_series) {
        nlohmann::json jn{{"node", n.node},
                          {"time_s", n.time_s},
                          {"estimate_arena", {n.estimate_arena.x, n.estimate_arena.y}},
                          {"reference_arena", {n.reference_arena.x, n.reference_arena.y}},
                          {"position_error_m", n.position_error_m},
                          {"travelled_m", n.travelled_m},
                          {"drift_pct", n.drift_pct}};
        jn["thesis_error_pct"] =
            n.thesis_error_pct ? nlohmann::json(*n.thesis_error_pct) : nlohmann::json(nullptr);
        jr["node_series"].push_back(jn);
      }
    }
    j["robots"].push_back(jr);
  }
  if (m.radio)
    j["radio"] = {{"sent", m.radio->sent},
                  {"delivered", m.radio->delivered},
                  {"lost", m.radio->lost},
                  {"out_of_range", m.radio->out_of_range},
                  {"blocked", m.radio->blocked},
                  {"queue_dropped", m.radio->queue_dropped},
                  {"bytes_sent", m.radio->bytes_sent},
                  {"bytes_delivered", m.radio->bytes_delivered},
                  {"bytes_sent_by_node", m.radio->bytes_sent_by_node}};
  if (m.radio && m.radio->decode)
    for (const auto& [k, v] : *m.radio->decode) j["radio"]["decode"][k] = v;
  return j;
}

}  // namespace swarmmap::eval
