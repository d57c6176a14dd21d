#include "snav/os/input_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>

#include "test_support.h"

namespace snav::os {
namespace {

std::string refusal(const std::string& path, std::size_t limit = kDefaultInputLimit) {
  try {
    read_input_file(path, "scene", limit);
  } catch (const InputFileError& e) {
    EXPECT_EQ(e.path(), path);
    return e.what();
  }
  return "accepted";
}

TEST(InputFile, ReadsARegularFileWhole) {
  const std::string path = test::write_temp("input_ok.txt", std::string(100000, 'x') + "end");
  EXPECT_EQ(read_input_file(path, "scene").size(), 100003u);
  EXPECT_EQ(read_input_file(test::write_temp("input_empty.txt", ""), "scene"), "");
}

TEST(InputFile, RefusesDevicesFoldersAndFifosWithoutReadingThem) {
  // /dev/zero never ends and once grew a process to gigabytes; a FIFO blocked forever.
  EXPECT_NE(refusal("/dev/zero").find("/dev/zero: is a character device, not a regular file"),
            std::string::npos);
  EXPECT_NE(refusal(test::temp_dir().string()).find("is a folder, not a regular file"),
            std::string::npos);
  const std::string fifo = (test::temp_dir() / "input.fifo").string();
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(refusal(fifo).find("is a FIFO, not a regular file"), std::string::npos);
  ::unlink(fifo.c_str());
}

TEST(InputFile, RefusesAFileAboveTheLimitSayingHowToRaiseIt) {
  const std::string path = test::write_temp("input_big.txt", std::string(3 << 20, 'x'));
  const std::string why = refusal(path, std::size_t{2} << 20);
  EXPECT_NE(why.find("the file is 3 MiB, above the input limit of 2 MiB"), std::string::npos)
      << why;
  EXPECT_NE(why.find("SNAV_MAX_INPUT_MB"), std::string::npos);
  EXPECT_EQ(read_input_file(path, "scene", std::size_t{4} << 20).size(), std::size_t{3} << 20);
}

TEST(InputFile, RefusesANameWithANulInside) {
  const std::string path = snav::test::write_temp("nul.yaml", "rooms: []\n");
  const std::string named = path + std::string("\0junk", 5);
  try {
    read_input_file(named, "scene");
    ADD_FAILURE() << "a name with a NUL was opened as " << path;
  } catch (const InputFileError& e) {
    EXPECT_NE(std::string(e.what()).find("NUL"), std::string::npos) << e.what();
  }
}

TEST(InputFile, NamesAMissingFile) {
  EXPECT_NE(refusal("/nonexistent/scene.yaml").find("cannot open the file: no such file"),
            std::string::npos);
}

TEST(InputFile, TheLimitComesFromTheEnvironmentAndIsValidated) {
  ::unsetenv("SNAV_MAX_INPUT_MB");
  EXPECT_EQ(input_limit(), kDefaultInputLimit);
  ::setenv("SNAV_MAX_INPUT_MB", "100", 1);
  EXPECT_EQ(input_limit(), std::size_t{100} << 20);
  for (const char* bad : {"0", "-1", "1e3", "abc", "65537", "12MB"}) {
    ::setenv("SNAV_MAX_INPUT_MB", bad, 1);
    EXPECT_THROW(input_limit(), InputFileError) << bad;
  }
  ::unsetenv("SNAV_MAX_INPUT_MB");
}

}  // namespace
}  // namespace snav::os
