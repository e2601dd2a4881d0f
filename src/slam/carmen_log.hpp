// CARMEN robot logs (.clf), plain or bzip2-compressed (.clf.bz2, read through libbz2 as a
// stream, never unpacked to disk). The reader hands out the odometry and laser lines in file
// order; every other kind of line is skipped and counted by its first word.
//
// Line formats (CARMEN 0.7 logger; every angle in rad, every length in m, stamps in s):
//   ODOM x y theta tv rv accel ipc_timestamp ipc_hostname logger_timestamp
//   FLASER n r1..rn x y theta odom_x odom_y odom_theta ipc_timestamp ipc_hostname logger_ts
//   RLASER  (as FLASER, the rear laser)
//   ROBOTLASER1 laser_type start_angle field_of_view angular_resolution maximum_range
//     accuracy remission_mode n r1..rn m e1..em laser_x laser_y laser_theta robot_x robot_y
//     robot_theta tv rv forward_safety_dist side_safety_dist turn_axis ipc_timestamp
//     ipc_hostname logger_timestamp
// FLASER and RLASER carry no beam geometry: they are the old SICK LMS format, the field of view
// is 180 degrees starting at -90 degrees (to the right), n beams 180/n degrees apart (181 and 361
// beams: 180/(n-1), the first and last beam on the +-90 degree lines).
//
// No return: a SICK LMS reports "nothing seen" as its saturation value, at or beyond its maximum
// range. A reading >= the laser's maximum range is therefore "nothing seen", not an obstacle.
// The maximum range comes from the line (ROBOTLASER1), from PARAM robot_front_laser_max /
// robot_rear_laser_max when the log has them, else from ReaderOptions::default_max_range_m.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "core/pose2.hpp"

namespace swarmmap::slam {

/// One wheel-odometry line.
struct OdometryRecord {
  double timestamp_s = 0;  ///< ipc_timestamp (s, Unix time)
  Pose2 pose;              ///< odometry pose (m, m, rad) in the odometry frame
  double tv_m_s = 0;       ///< translational velocity (m/s)
  double rv_rad_s = 0;     ///< rotational velocity (rad/s)
  int line = 0;            ///< 1-based line in the file
};

enum class LaserSource : std::uint8_t { Front, Rear, Robot };

/// One laser scan.
struct LaserRecord {
  LaserSource source = LaserSource::Front;
  double timestamp_s = 0;         ///< ipc_timestamp (s): what the relation files name
  double logger_timestamp_s = 0;  ///< logger_timestamp (s, since the log began)
  double start_angle_rad = 0;     ///< bearing of beam 0 in the laser frame (rad, CCW from x)
  double angle_step_rad = 0;      ///< bearing increment between beams (rad)
  double max_range_m = 0;         ///< readings >= this are "nothing seen"
  std::vector<float> ranges_m;    ///< one per beam (m), as logged
  Pose2 laser_pose;               ///< laser pose as logged (the logger's own estimate)
  Pose2 odom_pose;                ///< robot odometry pose at the scan (m, m, rad)
  int line = 0;                   ///< 1-based line in the file

  /// True when beam i saw something: finite, positive and below the maximum range.
  bool is_return(std::size_t i) const {
    const float r = ranges_m[i];
    return r > 0.0f && r < max_range_m;
  }
  double bearing(std::size_t i) const { return start_angle_rad + angle_step_rad * double(i); }
};

using CarmenRecord = std::variant<OdometryRecord, LaserRecord>;

struct ReaderOptions {
  /// Maximum range (m) of a FLASER/RLASER laser whose log says nothing about it. 80 m is the
  /// longest range of the SICK LMS 2xx (its 8/16/32/80 m modes), the laser behind every Radish
  /// FLASER log; the saturation values these lasers write (81.83, 81.91 m) lie at or beyond it.
  double default_max_range_m = 80.0;
};

/// What the reader met, for a log's summary.
struct ReaderStats {
  long lines = 0;
  long odometry = 0;
  long front_laser = 0;
  long rear_laser = 0;
  long robot_laser = 0;
  long comments = 0;                    ///< lines starting with '#' and blank lines
  std::map<std::string, long> skipped;  ///< other kinds, by first word
  long laser_stamps_backwards = 0;      ///< laser stamps earlier than the previous laser's
  long no_returns = 0;                  ///< laser readings >= max range
};

/// Streams a CARMEN log. Throws swarmmap::Error (file, line, field) on a malformed line, and
/// Error (file) on a file that cannot be opened or whose bzip2 data is corrupt or truncated.
class CarmenReader {
 public:
  explicit CarmenReader(const std::string& path, ReaderOptions options = {});
  ~CarmenReader();
  CarmenReader(const CarmenReader&) = delete;
  CarmenReader& operator=(const CarmenReader&) = delete;

  /// The next ODOM or laser record in file order; false at the end of the file.
  bool next(CarmenRecord& out);
  const ReaderStats& stats() const { return stats_; }
  const std::string& path() const { return path_; }
  /// Bytes of (decompressed) text read so far, for progress.
  std::uint64_t bytes_read() const;
  /// Bytes of the file itself consumed so far (compressed bytes for a .bz2), for progress.
  std::uint64_t compressed_bytes_read() const;

 private:
  struct Source;
  bool read_line(std::string& line);
  bool parse(const std::string& line, CarmenRecord& out);

  std::string path_;
  ReaderOptions options_;
  std::unique_ptr<Source> source_;
  ReaderStats stats_;
  double front_max_range_m_ = 0, rear_max_range_m_ = 0;
  double last_laser_stamp_s_ = 0;
  bool have_laser_stamp_ = false;
  std::string line_;
};

/// A whole log in memory (Intel: 13,631 scans, about 10 MB).
struct CarmenLog {
  std::vector<OdometryRecord> odometry;
  std::vector<LaserRecord> lasers;
  ReaderStats stats;
};
CarmenLog read_carmen_log(const std::string& path, ReaderOptions options = {});

}  // namespace swarmmap::slam
