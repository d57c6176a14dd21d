#include "snav/os/output_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "snav/os/input_file.h"
#include "test_support.h"

namespace snav::os {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// A fresh folder of its own for each test.
fs::path folder(const std::string& name) {
  const fs::path d = snav::test::temp_dir() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// Every file in `dir`, by name: a leftover temporary shows here.
std::vector<std::string> names(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string refusal(const CommandFiles& f) {
  try {
    check_outputs(f);
  } catch (const OutputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(CheckOutputs, RefusesAnOutputThatIsAnInputByNameHardLinkOrSymbolicLink) {
  const fs::path d = folder("same");
  std::ofstream(d / "scene.yaml") << "rooms: []\n";
  fs::create_hard_link(d / "scene.yaml", d / "hard.yaml");
  fs::create_symlink(d / "scene.yaml", d / "soft.yaml");
  const std::string in = (d / "scene.yaml").string();
  for (const std::string out : {in, (d / "." / "scene.yaml").string(), (d / "hard.yaml").string(),
                                (d / "soft.yaml").string()}) {
    const std::string m = refusal({{in}, {out}, {}});
    EXPECT_NE(m.find("is an input of this command too"), std::string::npos) << out << ": " << m;
    EXPECT_NE(m.find("fix:"), std::string::npos);
  }
  EXPECT_EQ(refusal({{in}, {(d / "other.yaml").string()}, {}}), "accepted");
}

TEST(CheckOutputs, RefusesTwoOutputsOfOneFileAndAFolderThatIsAnInput) {
  const fs::path d = folder("two");
  fs::create_directories(d / "shard_0");
  const std::string a = (d / "a.svg").string();
  EXPECT_NE(refusal({{}, {a, (d / "x" / ".." / "a.svg").string()}, {}}).find("two outputs"),
            std::string::npos);
  EXPECT_NE(refusal({{(d / "shard_0").string()}, {}, {(d / "shard_0").string()}})
                .find("is an input of this command too"),
            std::string::npos);
  EXPECT_NE(refusal({{}, {(d / "shard_0").string()}, {}}).find("is a folder"), std::string::npos);
  EXPECT_NE(refusal({{}, {""}, {}}).find("empty"), std::string::npos);
}

TEST(CheckOutputs, RefusesAnOutputReadEarlierInTheCommand) {
  const fs::path d = folder("read");
  const std::string image = (d / "map.pgm").string();
  std::ofstream(image) << "P5 1 1 255\n";
  const InputRecord record;
  read_input_file(image, "map image");
  // A file the first input named (a map's image): no declared input, but read.
  EXPECT_NE(refusal({{}, {image}, {}}).find("read as " + image), std::string::npos);
  try {
    write_file_atomic(image, "overwritten");
    ADD_FAILURE() << "an input read was overwritten";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("is an input of this command too"), std::string::npos);
  }
  EXPECT_EQ(read(image), "P5 1 1 255\n");
  // An update in place is allowed where it is meant.
  write_file_atomic(image, "updated", InPlace::Allowed);
  EXPECT_EQ(read(image), "updated");
}

TEST(CheckOutputs, NothingIsRememberedWithoutARecord) {
  const fs::path d = folder("norecord");
  const std::string f = (d / "f.txt").string();
  std::ofstream(f) << "x";
  read_input_file(f, "file");
  EXPECT_FALSE(input_read_as(f));
  write_file_atomic(f, "y");
  EXPECT_EQ(read(f), "y");
}

TEST(WriteFilesAtomic, WritesAllOrNoneAndLeavesNoTemporaryFile) {
  const fs::path d = folder("batch");
  std::ofstream(d / "old.yaml") << "old";
  fs::create_directories(d / "blocked");
  // The second output is a folder: refused before the first is written.
  EXPECT_THROW(
      write_files_atomic({{(d / "old.yaml").string(), "new"}, {(d / "blocked").string(), "x"}}),
      OutputError);
  EXPECT_EQ(read(d / "old.yaml"), "old");
  EXPECT_EQ(names(d), (std::vector<std::string>{"blocked", "old.yaml"}));
  // A second output that cannot be created (its folder is read-only) leaves the first as it was.
  if (::geteuid() != 0) {
    fs::create_directories(d / "ro");
    fs::permissions(d / "ro", fs::perms::owner_read | fs::perms::owner_exec);
    EXPECT_THROW(write_files_atomic(
                     {{(d / "old.yaml").string(), "new"}, {(d / "ro" / "b.yaml").string(), "x"}}),
                 OutputError);
    EXPECT_EQ(read(d / "old.yaml"), "old");
    fs::permissions(d / "ro", fs::perms::owner_all);
    fs::remove(d / "ro");
  }
  // A folder made for the first output goes again when the second cannot be written.
  EXPECT_THROW(write_files_atomic({{(d / "op" / "deep" / "s.yaml").string(), "s"},
                                   {"/proc/snav_no_such.svg", "x"}}),
               OutputError);
  EXPECT_FALSE(fs::exists(d / "op"));
  write_files_atomic({{(d / "old.yaml").string(), "new"}, {(d / "b.yaml").string(), "b"}});
  EXPECT_EQ(read(d / "old.yaml"), "new");
  EXPECT_EQ(read(d / "b.yaml"), "b");
  EXPECT_EQ(names(d), (std::vector<std::string>{"b.yaml", "blocked", "old.yaml"}));
}

TEST(WriteFilesAtomic, NeverWritesThroughALinkOrIntoAFifoPlantedBesideTheOutput) {
  const fs::path d = folder("planted");
  std::ofstream(d / "victim") << "keep";
  // Where a fixed temporary name once was: a link and a FIFO there change nothing.
  fs::create_symlink(d / "victim", d / "out.svg.tmp");
  ASSERT_EQ(::mkfifo((d / "fifo").c_str(), 0600), 0);
  write_file_atomic((d / "out.svg").string(), "<svg/>");
  EXPECT_EQ(read(d / "victim"), "keep");
  EXPECT_EQ(read(d / "out.svg"), "<svg/>");
  // An output that is itself a link is replaced as a file; its target is untouched.
  fs::create_symlink(d / "victim", d / "link.svg");
  write_file_atomic((d / "link.svg").string(), "new");
  EXPECT_EQ(read(d / "victim"), "keep");
  EXPECT_FALSE(fs::is_symlink(d / "link.svg"));
  EXPECT_THROW(write_file_atomic((d / "fifo").string(), "x"), OutputError);  // no hang
}

TEST(WriteFilesAtomic, AKilledWriterLeavesNoTemporaryFile) {
  const fs::path d = folder("killed");
  const std::string big(64 << 20, 'x');
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    // Keeps writing until killed.
    for (;;) write_file_atomic((d / "big.bin").string(), big);
  }
  ::usleep(300000);
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  for (const std::string& n : names(d))
    EXPECT_EQ(n, "big.bin") << "a temporary file was left: " << n;
}

TEST(PendingFile, IsRemovedUnlessCommitted) {
  const fs::path d = folder("pending");
  std::string tmp;
  {
    PendingFile f((d / "run.mp4").string());
    tmp = f.temporary();
    EXPECT_TRUE(fs::exists(tmp));
  }
  EXPECT_FALSE(fs::exists(tmp));
  EXPECT_FALSE(fs::exists(d / "run.mp4"));
  {
    PendingFile f((d / "run.mp4").string());
    std::ofstream(f.temporary()) << "video";
    f.commit();
  }
  EXPECT_EQ(read(d / "run.mp4"), "video");
  EXPECT_EQ(names(d), std::vector<std::string>{"run.mp4"});
}

TEST(LineAppender, AppendsWholeLinesAndRefusesALink) {
  const fs::path d = folder("append");
  {
    LineAppender a((d / "results.jsonl").string());
    a.append("{\"a\":1}\n");
  }
  {
    LineAppender a((d / "results.jsonl").string());
    a.append("{\"b\":2}\n");
  }
  EXPECT_EQ(read(d / "results.jsonl"), "{\"a\":1}\n{\"b\":2}\n");
  {
    LineAppender a((d / "results.jsonl").string(), LineAppender::Start::Empty, false);
    a.append("c\n");
  }
  EXPECT_EQ(read(d / "results.jsonl"), "c\n");
  std::ofstream(d / "victim") << "keep";
  fs::create_symlink(d / "victim", d / "link.jsonl");
  try {
    LineAppender a((d / "link.jsonl").string());
    ADD_FAILURE() << "opened through a link";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("symbolic link"), std::string::npos);
  }
  EXPECT_EQ(read(d / "victim"), "keep");
}

}  // namespace
}  // namespace snav::os
