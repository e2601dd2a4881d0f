#include "team/team_merge_settings.hpp"

namespace swarmmap::team {

const ConfigTable<TeamMergeSettings>& team_merge_config_table() {
  static const ConfigTable<TeamMergeSettings> table = [] {
    ConfigTable<TeamMergeSettings> t;
    t.flag(
         "unknown_start_poses", [](auto& c) -> auto& { return c.unknown_start_poses; },
         "each robot keeps its own frame; the master merges a member's grid only once map "
         "alignment places it with omega >= align_min_omega (Birk & Carpin), events "
         "team_merge_accepted / team_merge_rejected (protocol dsct)")
        .number(
            "align_retry_s", [](auto& c) -> auto& { return c.align_retry_s; }, 0.1, 3600.0,
            "a rejected alignment is tried again after this, as the maps grow (s)")
        .number(
            "align_min_omega", [](auto& c) -> auto& { return c.align_min_omega; }, 0.5, 1.0,
            "acceptance index omega = agr / (agr + dis) needed to merge")
        .integer(
            "align_min_overlap_cells", [](auto& c) -> auto& { return c.align_min_overlap_cells; },
            1, 100000000, "cells both grids know (agr + dis) needed to merge")
        .number(
            "align_max_rotation_deg", [](auto& c) -> auto& { return c.align_max_rotation_deg; },
            0.0, 180.0,
            "relative rotation searched about zero (deg): robots with a compass share the "
            "world's axes up to its error; 180, or any robot without a compass: every rotation")
        .integer(
            "align_confirmations", [](auto& c) -> auto& { return c.align_confirmations; }, 1, 10,
            "successive attempts (align_retry_s apart) that must pass and agree within 0.2 m and "
            "5 deg before a member is merged (1: the first passing attempt)")
        .number(
            "map_share_period_s", [](auto& c) -> auto& { return c.map_share_period_s; }, 0.0,
            3600.0,
            "a member sends its grid's delta to the master at most this often (s; 0: as soon as "
            "the last one is acknowledged, about every second step; the master fuses once a "
            "second)");
    return t;
  }();
  return table;
}

const ConfigTable<MlifSettings>& mlif_config_table() {
  static const ConfigTable<MlifSettings> table = [] {
    ConfigTable<MlifSettings> t;
    t.flag(
         "enabled", [](auto& c) -> auto& { return c.enabled; },
         "the master filters its fused grid with the three MLIF layers (protocol dsct)")
        .number(
            "age_out_s", [](auto& c) -> auto& { return c.age_out_s; }, 0.1, 1e6,
            "cells seen only by robots that left fade linearly to unknown over this (s)")
        .number(
            "body_radius_m", [](auto& c) -> auto& { return c.body_radius_m; }, 0.001, 1.0,
            "a teammate's body radius: Occupied cells that appeared under a teammate and were not "
            "hit again once it moved on are cleared (m)")
        .number(
            "min_speck_m", [](auto& c) -> auto& { return c.min_speck_m; }, 0.0, 10.0,
            "Occupied 8-connected components of fewer than ceil(min_speck_m / cell) cells are "
            "removed (m; 0: none)");
    return t;
  }();
  return table;
}

}  // namespace swarmmap::team
