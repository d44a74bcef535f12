// Which real library the shim forwards to: the override, else the next one
// on LD_LIBRARY_PATH after the shim's directory, else the system's; never
// the shim itself, however it is reached.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "real_library.h"

namespace fs = std::filesystem;
using sve::tracer::FileId;
using sve::tracer::LibrarySearch;
using sve::tracer::locate_real_library;

namespace {

class LocateRealLibrary : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::path(::testing::TempDir()) / ("sve_tracer_locate_" + std::to_string(::getpid()) + "_" +
                                              ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    for (const char* d : {"shim", "a", "b", "system"}) fs::create_directories(root_ / d);
    for (const char* d : {"shim", "a", "b", "system"}) std::ofstream(root_ / d / "libGLESv1_CM.so.1") << d;
    ASSERT_TRUE(sve::tracer::file_id(path("shim"), &shim_));
  }
  void TearDown() override { fs::remove_all(root_); }

  std::string dir(const char* d) const { return (root_ / d).string(); }
  std::string path(const char* d) const { return (root_ / d / "libGLESv1_CM.so.1").string(); }
  std::string locate(const std::string& ld_path, const std::string& override_path = "") const {
    const std::string shim_dir = dir("shim"), system_dir = dir("system");
    return locate_real_library({"libGLESv1_CM.so.1", override_path, ld_path, shim_dir, shim_, system_dir});
  }

  fs::path root_;
  FileId shim_;
};

TEST_F(LocateRealLibrary, TheOverrideWinsOverThePath) {
  EXPECT_EQ(locate(dir("shim") + ":" + dir("a"), path("b")), path("b"));
}

TEST_F(LocateRealLibrary, AnOverrideThatIsTheShimIsRefused) {
  fs::create_symlink(path("shim"), root_ / "alias.so.1");
  EXPECT_THROW(locate("", (root_ / "alias.so.1").string()), std::runtime_error);
  EXPECT_THROW(locate("", path("shim")), std::runtime_error);
}

TEST_F(LocateRealLibrary, AMissingOverrideIsAnError) {
  EXPECT_THROW(locate(dir("a"), (root_ / "nothing.so.1").string()), std::runtime_error);
}

TEST_F(LocateRealLibrary, TakesTheFirstEntryAfterTheShimsDirectory) {
  EXPECT_EQ(locate(dir("a") + ":" + dir("shim") + ":" + dir("b")), path("b"));
  EXPECT_EQ(locate(dir("shim") + "::" + dir("a") + ":" + dir("b")), path("a"));
}

TEST_F(LocateRealLibrary, TheShimReachedThroughAnotherDirectoryIsSkipped) {
  // A second directory holding a symlink to the shim (or the shim's own
  // directory under another name) must not count as the real library.
  fs::create_directories(root_ / "link");
  fs::create_symlink(path("shim"), root_ / "link" / "libGLESv1_CM.so.1");
  fs::create_directory_symlink(root_ / "shim", root_ / "shim_alias");
  EXPECT_EQ(locate(dir("shim") + ":" + dir("link") + ":" + dir("shim_alias") + ":" + dir("b")), path("b"));
}

TEST_F(LocateRealLibrary, WithoutTheShimOnThePathEveryEntryCounts) {  // LD_PRELOAD
  EXPECT_EQ(locate(dir("a") + ":" + dir("b")), path("a"));
}

TEST_F(LocateRealLibrary, FallsBackToTheSystemDirectory) {
  EXPECT_EQ(locate(""), path("system"));
  EXPECT_EQ(locate(dir("a") + ":" + dir("shim")), path("system"));
}

TEST_F(LocateRealLibrary, NoLibraryAnywhereIsAnErrorNamingTheVariables) {
  fs::remove(path("system"));
  try {
    locate(dir("shim"));
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("SVE_REAL_GLES"), std::string::npos) << e.what();
  }
}

}  // namespace
