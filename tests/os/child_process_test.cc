#include "snav/os/child_process.h"

#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <string>

#include "test_support.h"

namespace snav::os {
namespace {

TEST(ChildProcess, ArgumentsReachTheProgramAsTheyAreWithNoShell) {
  // What a shell would run (quotes, ;, $IFS, backticks) is one argument, printed back.
  const std::string hostile = "x';touch${IFS}PWNED;'`touch PWNED2`";
  const ProcessResult r = run_process({"printf", "%s", hostile});
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.output, hostile);
  EXPECT_FALSE(std::filesystem::exists("PWNED"));
  EXPECT_FALSE(std::filesystem::exists("PWNED2"));
}

TEST(ChildProcess, AProgramThatIsNotThereIsAnErrorAtOnce) {
  EXPECT_EQ(run_process({"snav-no-such-program"}).status, 127);
  try {
    ChildProcess p({"snav-no-such-program", "-y"});
    FAIL() << "started a program that does not exist";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("snav-no-such-program cannot be started"),
              std::string::npos);
  }
}

TEST(ChildProcess, FeedsInputAndKeepsWhatItPrinted) {
  ChildProcess p({"sh", "-c", "wc -c; echo said >&2; exit 3"});
  const std::string data(100000, 'a');
  EXPECT_TRUE(p.write(data.data(), data.size()));
  EXPECT_EQ(p.finish(), 3);
  EXPECT_NE(p.output().find("100000"), std::string::npos) << p.output();
  EXPECT_NE(p.output().find("said"), std::string::npos);
}

TEST(ChildProcess, AReaderThatQuitsIsAFailedWriteNeverASigpipe) {
  // SIGPIPE left at its default action: it would kill this test if it reached the process.
  struct sigaction old {};
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigaction(SIGPIPE, &dfl, &old);
  ChildProcess p({"sh", "-c", "head -c 10 >/dev/null; echo gone >&2"});
  const std::string frame(1 << 20, 'f');
  bool ok = true;
  for (int k = 0; k < 64 && ok; ++k) ok = p.write(frame.data(), frame.size());
  EXPECT_FALSE(ok);
  EXPECT_EQ(p.finish(), 0);
  EXPECT_NE(p.output().find("gone"), std::string::npos);
  sigset_t pending;
  sigpending(&pending);
  EXPECT_FALSE(sigismember(&pending, SIGPIPE));  // taken off the queue, not left pending
  sigaction(SIGPIPE, &old, nullptr);
}

TEST(ChildProcess, TheChildGetsSigpipesDefaultActionWhateverThisProcessDoes) {
  // An ignored SIGPIPE is inherited across exec: a child writing to a closed pipe would spin
  // on EPIPE instead of ending. The kernel shows the child's ignored signals in /proc.
  signal(SIGPIPE, SIG_IGN);
  const ProcessResult r = run_process({"sh", "-c", "grep SigIgn /proc/self/status"});
  signal(SIGPIPE, SIG_DFL);
  ASSERT_EQ(r.status, 0);
  // SIGPIPE is signal 13: bit 12 of the ignored mask (hex), the fourth digit from the right.
  const std::string mask = r.output.substr(r.output.find_last_of(" \t") + 1);
  const unsigned long bits = std::stoul(mask, nullptr, 16);
  EXPECT_EQ(bits & (1ul << 12), 0ul) << r.output;
}

}  // namespace
}  // namespace snav::os
