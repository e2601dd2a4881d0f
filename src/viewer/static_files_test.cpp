#include "viewer/static_files.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include <unistd.h>

namespace swarmmap::viewer {
namespace {

namespace fs = std::filesystem;

class StaticFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("swarmmap_static_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "site" / "sub");
    fs::create_directories(root_ / "secret");
    write(root_ / "site" / "index.html", "<p>hi</p>");
    write(root_ / "site" / "sub" / "a.js", "1");
    write(root_ / "site" / ".hidden", "x");
    write(root_ / "secret" / "key.txt", "k");
    fs::create_symlink(root_ / "secret" / "key.txt", root_ / "site" / "leak.txt");
    fs::create_symlink(root_ / "secret", root_ / "site" / "leakdir");
    fs::create_symlink(root_ / "site" / "sub" / "a.js", root_ / "site" / "inside.js");
    site_ = fs::canonical(root_ / "site");
  }
  void TearDown() override { fs::remove_all(root_); }
  static void write(const fs::path& p, const std::string& s) { std::ofstream(p) << s; }
  fs::path root_, site_;
};

TEST_F(StaticFiles, ServesFilesInsideTheRoot) {
  EXPECT_EQ(resolve_static(site_, "sub/a.js"), site_ / "sub" / "a.js");
  EXPECT_EQ(resolve_static(site_, "", "index.html"), site_ / "index.html");
  EXPECT_EQ(resolve_static(site_, "sub%2Fa.js"), site_ / "sub" / "a.js");
  EXPECT_EQ(resolve_static(site_, "//sub//a.js"), site_ / "sub" / "a.js");  // never absolute
  // A symlink to a file inside the root is followed.
  EXPECT_EQ(resolve_static(site_, "inside.js"), site_ / "sub" / "a.js");
}

TEST_F(StaticFiles, RefusesTraversalHiddenFilesAndDirectories) {
  for (const char* t : {"../secret/key.txt", "sub/../../secret/key.txt", "%2e%2e/secret/key.txt",
                        "%2E%2E%2Fsecret%2Fkey.txt", "..%2fsecret/key.txt", "sub/./a.js",
                        "..\\secret\\key.txt", "%5c..%5csecret", "a.js%00.html", "%zz", "%2",
                        ".hidden", "leak.txt", "leakdir/key.txt", "sub", "sub/", "missing.js"}) {
    EXPECT_FALSE(resolve_static(site_, t).has_value()) << t;
  }
  // An absolute path is taken relative to the root, never as the file system's.
  EXPECT_FALSE(resolve_static(site_, (root_ / "secret" / "key.txt").string()).has_value());
}

TEST(PercentDecode, DecodesAndRejectsMalformedEscapes) {
  EXPECT_EQ(percent_decode("a%20b%2Fc"), "a b/c");
  EXPECT_EQ(percent_decode("100%"), std::nullopt);
  EXPECT_EQ(percent_decode("%g0"), std::nullopt);
  EXPECT_EQ(percent_decode("plain+text"), "plain+text");
}

TEST(MimeType, ByExtension) {
  EXPECT_EQ(mime_type("a/index.html"), "text/html; charset=utf-8");
  EXPECT_EQ(mime_type("app.JS"), "text/javascript; charset=utf-8");
  EXPECT_EQ(mime_type("x.bin"), "application/octet-stream");
}

}  // namespace
}  // namespace swarmmap::viewer
