// The scenario's map-merging settings of a DSCT team (issue 12 section 3): unknown start poses
// (mapping::MapAligner with Birk & Carpin's acceptance index) and the MLIF layers (team/mlif.hpp)
// applied by the master to its fused grid. Each struct has one config table, read strictly from
// the scenario's `team` map (merging keys) and `team.mlif`, written back to
// scenario.resolved.yaml and into docs/team.md from the same rows.
#pragma once

#include "core/config_table.hpp"

namespace swarmmap::team {

/// `team.unknown_start_poses` and its alignment keys, and how often members send their grids
/// to the master (read from the `team` map itself).
struct TeamMergeSettings {
  /// Each robot keeps its own frame (its first fix); the master places members' grids in its
  /// frame by map alignment, accepted only at omega >= align_min_omega.
  bool unknown_start_poses = false;
  double align_retry_s = 10.0;         ///< a rejected alignment is tried again after this (s)
  double align_min_omega = 0.95;       ///< Birk & Carpin's acceptance threshold
  int align_min_overlap_cells = 2000;  ///< cells both grids know, at least this
  /// The relative rotation searched, +- this about zero (deg): robots with a compass keep
  /// frames with the world's axes, so two frames differ by the compass errors only (the 3pi+'s
  /// LIS3MDL: about 1 deg each). 180, or any robot without a compass: every rotation.
  double align_max_rotation_deg = 15.0;
  /// Successive attempts that must pass and agree on the placement before a member is merged.
  int align_confirmations = 2;
  /// A member sends its grid's delta at most this often (s; 0: whenever the last one was
  /// acknowledged). team::TeamMappingConfig::share_period_s; docs/team.md "Scale".
  double map_share_period_s = 0.0;
};
const ConfigTable<TeamMergeSettings>& team_merge_config_table();

/// `team.mlif`: the three MLIF layers on the master's fused grid.
struct MlifSettings {
  bool enabled = false;
  double age_out_s = 30.0;      ///< a departed robot's own cells fade to unknown over this (s)
  double body_radius_m = 0.05;  ///< a teammate's body (3pi+: 0.0485 m)
  /// An 8-connected Occupied component of fewer than ceil(min_speck_m / cell) cells (a speck
  /// shorter than this, in metres, along its longest chain) is removed.
  double min_speck_m = 0.05;
};
const ConfigTable<MlifSettings>& mlif_config_table();

}  // namespace swarmmap::team
