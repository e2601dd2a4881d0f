// write_file_atomic and AtomicWriteGroup: what they leave behind when they succeed and when they
// fail (a full device, an unwritable directory, a file-size limit part-way), and that what is not
// a regular file (a symbolic link, a FIFO, a device, "-") is never replaced.
#include "core/atomic_file.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/error.hpp"
#include "core/io_error.hpp"

namespace swarmmap {
namespace {

namespace fs = std::filesystem;

std::string fresh_dir(const std::string& tag) {
  const fs::path d =
      fs::temp_directory_path() / ("swarmmap-atomic-" + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> entries(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// A directory in which no file can be created: sysfs refuses new files even to root, who
// ignores permission bits; anyone else gets a directory without write permission.
std::string unwritable_dir(const std::string& tag) {
  if (::geteuid() == 0) return "/sys";
  const std::string d = fresh_dir(tag);
  fs::permissions(d, fs::perms::owner_read | fs::perms::owner_exec);
  return d;
}

TEST(AtomicFile, ReplacesARegularFileAndLeavesNoTemporary) {
  const std::string d = fresh_dir("regular");
  write_file_atomic(d + "/a.txt", "old\n");
  write_file_atomic(d + "/a.txt", "new content\n");
  EXPECT_EQ(slurp(d + "/a.txt"), "new content\n");
  EXPECT_EQ(entries(d), std::vector<std::string>{"a.txt"});
}

TEST(AtomicFile, FollowsSymbolicLinksToTheirTarget) {
  const std::string d = fresh_dir("symlink");
  fs::create_directories(d + "/real");
  write_file_atomic(d + "/real/t.json", "old");
  fs::create_symlink("real/t.json", d + "/link.json");  // relative, from the link's directory
  fs::create_symlink("link.json", d + "/link2.json");   // a chain
  write_file_atomic(d + "/link2.json", "{\"a\": 1}\n");
  EXPECT_TRUE(fs::is_symlink(d + "/link.json"));
  EXPECT_TRUE(fs::is_symlink(d + "/link2.json"));
  EXPECT_EQ(slurp(d + "/real/t.json"), "{\"a\": 1}\n");
  EXPECT_EQ(entries(d + "/real"), std::vector<std::string>{"t.json"});
  // A dangling link: its target is created, the link kept.
  fs::create_symlink(d + "/real/new.txt", d + "/dangling");
  write_file_atomic(d + "/dangling", "x");
  EXPECT_TRUE(fs::is_symlink(d + "/dangling"));
  EXPECT_EQ(slurp(d + "/real/new.txt"), "x");
  // A loop fails as open(2) would, with ELOOP.
  fs::create_symlink("loop_b", d + "/loop_a");
  fs::create_symlink("loop_a", d + "/loop_b");
  try {
    write_file_atomic(d + "/loop_a", "x");
    ADD_FAILURE() << "a symlink loop was written";
  } catch (const IoError& e) {
    EXPECT_EQ(e.error_number(), ELOOP);
  }
}

TEST(AtomicFile, WritesAFifoInPlace) {
  const std::string d = fresh_dir("fifo");
  const std::string fifo = d + "/pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string got;
  std::thread reader([&] { got = slurp(fifo); });
  write_file_atomic(fifo, "through the pipe\n");
  reader.join();
  EXPECT_EQ(got, "through the pipe\n");
  struct stat st {};
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  EXPECT_EQ(entries(d), std::vector<std::string>{"pipe"});
}

TEST(AtomicFile, WritesDevicesInPlaceAndReportsAFullOne) {
  write_file_atomic("/dev/null", "discarded");
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  try {
    write_file_atomic("/dev/full", "no room");
    ADD_FAILURE() << "/dev/full took the write";
  } catch (const IoError& e) {
    EXPECT_EQ(e.error_number(), ENOSPC);
    EXPECT_EQ(e.path(), "/dev/full");
    EXPECT_NE(std::string(e.what()).find("No space left on device (ENOSPC)"), std::string::npos)
        << e.what();
  }
  ASSERT_EQ(::stat("/dev/full", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST(AtomicFile, DashIsStandardOutput) {
  const std::string d = fresh_dir("dash");
  std::fflush(stdout);
  const int saved = ::dup(STDOUT_FILENO);
  const int fd = ::open((d + "/captured").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  ASSERT_GE(fd, 0);
  ::dup2(fd, STDOUT_FILENO);
  std::printf("before ");  // buffered by stdio: must come out first
  write_file_atomic("-", "{\"json\": true}\n");
  std::fflush(stdout);
  ::dup2(saved, STDOUT_FILENO);
  ::close(fd);
  ::close(saved);
  EXPECT_EQ(slurp(d + "/captured"), "before {\"json\": true}\n");
  EXPECT_FALSE(fs::exists("-"));
}

TEST(AtomicFile, UnwritableDirectoryNamesTheFileAndTheReason) {
  const std::string d = unwritable_dir("unwritable");
  const std::string target = d + "/swarmmap-test-out.json";
  try {
    write_file_atomic(target, "x");
    ADD_FAILURE() << "wrote into " << d;
  } catch (const IoError& e) {
    EXPECT_EQ(e.path(), target);
    EXPECT_TRUE(e.error_number() == EACCES || e.error_number() == EPERM) << e.what();
    EXPECT_NE(std::string(e.what()).find(target), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(target));
}

TEST(AtomicFile, ADirectoryIsNotReplaced) {
  const std::string d = fresh_dir("isdir");
  fs::create_directories(d + "/sub");
  EXPECT_THROW(write_file_atomic(d + "/sub", "x"), IoError);
  EXPECT_TRUE(fs::is_directory(d + "/sub"));
}

// A file-size limit (RLIMIT_FSIZE, SIGXFSZ ignored) makes the write fail part-way with EFBIG,
// after the temporary file exists: it is removed and the old file is kept.
TEST(AtomicFile, AWriteFailingPartWayRemovesItsTemporaryAndKeepsTheOldFile) {
  const std::string d = fresh_dir("efbig");
  write_file_atomic(d + "/big.bin", "the old content\n");
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit saved{};
  ::getrlimit(RLIMIT_FSIZE, &saved);
  rlimit lim = saved;
  lim.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &lim), 0);
  int err = 0;
  try {
    write_file_atomic(d + "/big.bin", std::string(100000, 'x'));
  } catch (const IoError& e) {
    err = e.error_number();
  }
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(err, EFBIG);
  EXPECT_EQ(slurp(d + "/big.bin"), "the old content\n");
  EXPECT_EQ(entries(d), std::vector<std::string>{"big.bin"});
}

TEST(AtomicWriteGroup, AllOrNone) {
  const std::string d = fresh_dir("group");
  {
    AtomicWriteGroup g;
    write_file_atomic(d + "/a.json", "a");
    EXPECT_FALSE(fs::exists(d + "/a.json"));  // staged, not in place
    EXPECT_THROW(write_file_atomic(d + "/missing/b.png", "b"), IoError);
    // The command fails here: the group goes without commit().
  }
  EXPECT_TRUE(entries(d).empty());
  {
    AtomicWriteGroup g;
    write_file_atomic(d + "/a.json", "a");
    write_file_atomic(d + "/b.png", "b");
    g.commit();
  }
  EXPECT_EQ(entries(d), (std::vector<std::string>{"a.json", "b.png"}));
  EXPECT_EQ(slurp(d + "/b.png"), "b");
  // After commit() the thread writes directly again.
  write_file_atomic(d + "/c.txt", "c");
  EXPECT_EQ(slurp(d + "/c.txt"), "c");
}

// An input that never ends (a device, a FIFO fed for ever) or is absurdly large is refused at the
// bound, with the path and the limit, instead of exhausting memory; a file under it is read whole.
TEST(ReadFile, StopsAtTheBoundOnADeviceAndReadsAFileUnderItWhole) {
  try {
    read_file("/dev/zero", std::size_t{1} << 20);
    FAIL() << "read /dev/zero without an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/zero"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("larger than 1 MiB"), std::string::npos) << e.what();
  }
  const std::string dir = fresh_dir("read_bound");
  const std::string path = dir + "/exact.bin";
  std::string bytes(std::size_t{1} << 20, '\0');
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>(i * 131 % 251);
  std::ofstream(path, std::ios::binary) << bytes;
  EXPECT_EQ(read_file(path, bytes.size()), bytes);  // exactly at the bound: accepted, unchanged
  EXPECT_THROW(read_file(path, bytes.size() - 1), Error);
}

}  // namespace
}  // namespace swarmmap
