// writeFileAtomic: the one writer every output goes through.
#include "bifa/geometry/file_io.h"

#include "test_files.h"

#include <gtest/gtest.h>

#include <unistd.h>

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("bifa-file-io-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

}  // namespace

TEST(FileIo, WritesAndReplacesWholeFiles) {
  const fs::path p = scratch("a.txt");
  ASSERT_TRUE(bifa::geometry::writeFileAtomic(p, "first\n").empty());
  EXPECT_EQ(bifa::test::readBytes(p), "first\n");
  const std::string binary("x\0y\r\n", 5);
  ASSERT_TRUE(bifa::geometry::writeFileAtomic(p, binary).empty());
  EXPECT_EQ(bifa::test::readBytes(p), binary);
  EXPECT_FALSE(fs::exists(p.string() + ".tmp"));
}

TEST(FileIo, AFailedWriteNamesTheFileAndKeepsTheOldOne) {
  const fs::path p = scratch("kept.txt");
  ASSERT_TRUE(bifa::geometry::writeFileAtomic(p, "keep me").empty());
  // A folder where the file should go: the rename fails, the old file stays.
  const fs::path dir = scratch("is-a-folder");
  fs::create_directories(dir / "child");
  const bifa::Diagnostics ds = bifa::geometry::writeFileAtomic(dir, "lost");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].code, "io.write");
  EXPECT_EQ(ds[0].where.file, dir.string());
  EXPECT_TRUE(fs::is_directory(dir / "child"));
  EXPECT_FALSE(fs::exists(dir.string() + ".tmp"));
  // A folder that does not exist.
  const bifa::Diagnostics missing = bifa::geometry::writeFileAtomic(scratch("no") / "such" / "x.txt", "y");
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_NE(missing[0].message.find("such"), std::string::npos);
  EXPECT_EQ(bifa::test::readBytes(p), "keep me");
}

// `-o /dev/null` and the like: a device is written in place, never replaced
// by a renamed temporary (as root that turned /dev/null into a plain file).
TEST(FileIo, ADeviceIsWrittenInPlaceAndStaysADevice) {
  ASSERT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_TRUE(bifa::geometry::writeFileAtomic("/dev/null", "gone\n").empty());
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_FALSE(fs::exists("/dev/null.tmp"));
}

// A symlink stays a symlink; the file it points to gets the bytes, and a
// dangling one creates its target, as a shell's `>` does.
TEST(FileIo, ASymlinkIsKeptAndItsTargetReplaced) {
  const fs::path target = scratch("target.txt"), link = scratch("link.txt");
  fs::remove(link);
  ASSERT_TRUE(bifa::geometry::writeFileAtomic(target, "old").empty());
  fs::create_symlink(target, link);
  ASSERT_TRUE(bifa::geometry::writeFileAtomic(link, "new").empty());
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(bifa::test::readBytes(target), "new");
  const fs::path dangling = scratch("dangling.txt"), missing = scratch("made-by-link.txt");
  fs::remove(dangling);
  fs::remove(missing);
  fs::create_symlink(missing, dangling);
  ASSERT_TRUE(bifa::geometry::writeFileAtomic(dangling, "made").empty());
  EXPECT_TRUE(fs::is_symlink(dangling));
  EXPECT_EQ(bifa::test::readBytes(missing), "made");
}
