// LineFile: only whole lines reach the file, each flush one write(2); failed writes are IoError.
#include "core/line_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/io_error.hpp"

namespace swarmmap {
namespace {

namespace fs = std::filesystem;

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string temp_path(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("swarmmap-line-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return (d / name).string();
}

TEST(LineFile, TheFileOnlyEverHoldsWholeLines) {
  const std::string p = temp_path("lines.csv");
  LineFile f(p);
  f.line("t_s,robot");
  EXPECT_EQ(slurp(p), "");  // buffered
  // Lines of 37 bytes: the buffer passes kFlushBytes in the middle of no line, and what is on
  // disk after every line is a whole number of lines.
  const std::string row = "0.123456,r0,1.000000,2.000000,3.0000";
  std::size_t total = 10, on_disk_before = 0;
  bool wrote = false;
  for (int i = 0; i < 5000; ++i) {
    f.line(row);
    total += row.size() + 1;
    const std::size_t on_disk = fs::file_size(p);
    if (on_disk != on_disk_before) {
      // A flush writes all that is buffered, once the buffer holds kFlushBytes or more.
      wrote = true;
      ASSERT_EQ(on_disk, total);
      ASSERT_GE(total - on_disk_before, LineFile::kFlushBytes);
      on_disk_before = on_disk;
    } else {
      ASSERT_LT(total - on_disk_before, LineFile::kFlushBytes);
    }
  }
  EXPECT_TRUE(wrote);
  f.lines("a\nb\n");
  EXPECT_THROW(f.lines("no newline"), std::logic_error);
  f.close();
  const std::string all = slurp(p);
  EXPECT_EQ(all.size(), 10 + 5000 * (row.size() + 1) + 4);
  EXPECT_EQ(all.substr(all.size() - 4), "a\nb\n");
}

TEST(LineFile, AFullDeviceIsAnIoErrorNamingTheFile) {
  LineFile f("/dev/full");
  f.line("x");
  try {
    f.flush();
    ADD_FAILURE() << "/dev/full took the line";
  } catch (const IoError& e) {
    EXPECT_EQ(e.error_number(), ENOSPC);
    EXPECT_EQ(std::string(e.what()), "/dev/full: cannot write: No space left on device (ENOSPC)");
  }
}

TEST(LineFile, AFileThatCannotBeCreatedIsAnIoError) {
  try {
    LineFile f(temp_path("no-such-dir") + "/sub/trajectory.csv");
    ADD_FAILURE() << "created";
  } catch (const IoError& e) {
    EXPECT_EQ(e.error_number(), ENOENT);
    EXPECT_NE(std::string(e.what()).find("trajectory.csv: cannot create"), std::string::npos);
  }
}

}  // namespace
}  // namespace swarmmap
