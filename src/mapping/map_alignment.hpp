// The rigid transform between two occupancy grids whose frames are unknown to each other (two
// robots that started at unknown poses: issue 12 section 3), estimated from the overlap of what
// they know, and accepted or rejected.
//
// Search: correlative matching of grid B's occupied cells against a likelihood field of grid A
// (Olson 2009, "Real-time correlative scan matching", ICRA: the score of a transform is the sum,
// over B's occupied cells moved by it, of a table built once from A; the table is exp(-d^2 /
// 2 sigma^2) of the distance d to A's nearest occupied cell, less a penalty where A knows the cell
// as free). Every rotation in steps that move B's farthest cell by at most
// `rotation_step_cells` is searched; for each, the translations are searched by branch and bound
// over a pyramid of the table (Olson 2009's multi-resolution search, laid out as
// Cartographer's precomputation grids, Hess et al. 2016, "Real-time loop closure in 2D LIDAR
// SLAM": level k holds the maximum of the table over the 2^k x 2^k translations it
// stands for, so a level-k score bounds every finer score below it and a branch whose bound
// cannot beat the best found is cut; the top-level candidates of all rotations are descended best
// first). The best `candidates` distinct leaves are refined continuously (a pattern search on a
// bilinear interpolation of the table) below a cell and the rotation step, and the one with the
// best omega among those with enough overlap is taken: the highest score is not always the right
// transform (a large overlap of partly wrong walls can outscore a small right one).
//
// Acceptance (Birk & Carpin 2006, "Merging occupancy grid maps from multiple robots", Proc.
// IEEE 94(7)): over the cells both grids know (Occupied or Free) once B is moved,
// agr = cells with the same state, dis = cells with different states, and the acceptance index
// omega = agr / (agr + dis). A transform is accepted only when omega >= min_omega, the overlap
// (agr + dis) holds at least min_overlap_cells, and at least min_occupied_agreement of the
// agreeing cells are Occupied in both (an overlap of free space alone constrains nothing: two
// open floors agree under any shift), and no other distinct candidate passes these tests as well
// (the match must be unique: omega cannot tell a corridor's symmetric placements apart, nor two
// look-alike rooms). Otherwise the result says why it was rejected.
//
// Cells are the grids' own (both must have the same cell size); A's frame is the common frame.
// The inner scoring loop reads flat arrays prepared before the search and allocates nothing.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/pose2.hpp"
#include "mapping/occupancy_grid.hpp"

namespace swarmmap::mapping {

struct MapAlignmentConfig {
  double sigma_m = 0.05;                ///< likelihood field width (m), > 0
  double free_penalty = 0.5;            ///< subtracted where B's occupied lands on A's free, >= 0
  double rotation_step_cells = 1.5;     ///< B's farthest cell moves at most this per step (cells)
  double rotation_guess_rad = 0.0;      ///< search centre of the rotation (rad)
  double max_rotation_rad = 3.1415927;  ///< rotations within this of the guess (rad; pi = all)
  int point_stride_cells = 2;    ///< B scored at one point per this square of its occupied cells
  int levels = 5;                ///< branch-and-bound pyramid depth: 2^levels cells coarse
  int candidates = 4;            ///< distinct best transforms put to the omega test
  double distinct_m = 0.2;       ///< leaves closer than this (m) ...
  double distinct_rad = 0.0873;  ///< ... and this (rad, 5 deg) are one transform
  double min_omega = 0.95;       ///< Birk & Carpin acceptance threshold, in (0, 1]
  std::int64_t min_overlap_cells = 2000;     ///< agr + dis at least this
  std::int64_t min_occupied_agreement = 80;  ///< cells Occupied in both at least this
  /// Reject when a second distinct transform (farther than distinct_m or distinct_rad) passes
  /// the same tests: the match is not unique.
  bool reject_ambiguous = true;
};

struct MapAlignment {
  bool accepted = false;
  Pose2 b_to_a;            ///< grid B's frame in grid A's frame (m, rad)
  double omega = 0.0;      ///< agr / (agr + dis); 0 when nothing overlaps
  std::int64_t agree = 0;  ///< overlap cells with the same state
  std::int64_t disagree = 0;
  std::int64_t occupied_agree = 0;  ///< agreeing cells Occupied in both
  /// occupied_agree / (occupied_agree + disagree): omega without the free cells, which
  /// outnumber walls and agree under many wrong shifts (reported; not an acceptance test).
  double omega_occupied = 0.0;
  std::int64_t overlap_cells = 0;     ///< agree + disagree
  double score = 0.0;                 ///< the refined search score (table units summed)
  std::int64_t b_occupied_cells = 0;  ///< B's points scored (point_stride_cells squares)
  std::int64_t rotations = 0;         ///< rotations searched
  std::int64_t nodes = 0;             ///< branch-and-bound scores computed
  int candidates = 0;                 ///< distinct leaves refined and tested
  std::string reason;                 ///< why it was rejected ("" when accepted)
  /// The best omega of another distinct transform that passes every test too (0: none).
  double second_omega = 0.0;
};

/// The agreement of A and B with B placed at `b_to_a` (Birk & Carpin's agr and dis over the cells
/// both know; each of B's known cells is looked up at the A cell holding its centre). Fills
/// omega, agree, disagree, occupied_agree, overlap_cells of the result; the rest stays default.
MapAlignment agreement(const OccupancyGrid& a, const OccupancyGrid& b, const Pose2& b_to_a);

/// Aligns grids with reusable buffers: a long-lived aligner (a team master retrying merges as the
/// maps grow) allocates only when a grid is larger than any it aligned before.
class MapAligner {
 public:
  /// Error (swarmmap::Error) on a config outside the documented ranges.
  explicit MapAligner(MapAlignmentConfig config = {});
  const MapAlignmentConfig& config() const { return cfg_; }

  /// B's frame in A's frame, with the acceptance test applied. Error when the cell sizes differ.
  /// A grid with no occupied cell is rejected (reason says so), not an error.
  MapAlignment align(const OccupancyGrid& a, const OccupancyGrid& b);

 private:
  struct Candidate {
    int rot = 0;         ///< rotation index
    int tx = 0, ty = 0;  ///< translation (cells), the low corner of the block it stands for
    float score = 0.0f;
  };
  void build_tables(const OccupancyGrid& a, const CellBox& a_box);
  void rotate_points(double theta);
  float score_level(int level, int tx, int ty) const;
  double score_continuous(double theta, double tx_cells, double ty_cells) const;

  MapAlignmentConfig cfg_;
  double cell_m_ = 0.0;
  // Tables over A's known box grown by 2^levels cells on the low sides (level k: the max of
  // level 0 over the 2^k square above and right of each cell). Outside: 0 (A knows nothing).
  int tab_x0_ = 0, tab_y0_ = 0, tab_w_ = 0, tab_h_ = 0;
  std::vector<std::vector<float>> tables_;
  // B's occupied cells (centres, B frame, cells) and, per rotation, the A cells they fall in.
  std::vector<double> px_, py_;
  std::vector<int> rx_, ry_;
  int rot_min_x_ = 0, rot_max_x_ = 0, rot_min_y_ = 0, rot_max_y_ = 0;
  std::vector<Candidate> top_;     ///< every rotation's top-level candidates
  std::vector<Candidate> leaves_;  ///< the best distinct leaves, best first
};

/// One-shot convenience: MapAligner(config).align(a, b).
MapAlignment align_grids(const OccupancyGrid& a, const OccupancyGrid& b,
                         const MapAlignmentConfig& config = {});

/// The smallest box holding every cell of `g` whose state is not Unknown (empty when none).
CellBox known_box(const OccupancyGrid& g);

}  // namespace swarmmap::mapping
