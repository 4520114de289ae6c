// kill -9 in the middle of a stage loses at most the work since the last checkpoint: the rerun
// resumes from it and ends in bitwise the state an uninterrupted run reaches.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include <sys/wait.h>

#include "drpack/io/checkpoint.hpp"

namespace drpack {
namespace {

namespace fs = std::filesystem;

std::string command(const std::string& out) {
  return std::string("OMP_NUM_THREADS=1 ") + DRPACK_BINARY +
         " deposit " DRPACK_SOURCE_DIR "/tests/regression/data/resume.toml -o " + out;
}

TEST(Resume, KillNineThenRerunContinuesFromTheCheckpointBitwise) {
  const std::string base =
      fs::temp_directory_path().string() + "/drpack-resume-" + std::to_string(::getpid());
  fs::remove_all(base);
  ASSERT_EQ(std::system((command(base + "/straight") + " > " + base + "-straight.log 2>&1").c_str()), 0);

  const std::string killed = base + "/killed";
  const std::string start = command(killed) + " > " + base + "-killed.log 2>&1 & echo $! > " + base + ".pid";
  ASSERT_EQ(std::system(start.c_str()), 0);
  const std::string ckpt = killed + "/loose/checkpoint.drpk";
  for (int k = 0; k < 600 && !fs::exists(ckpt); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(fs::exists(ckpt)) << "no checkpoint was written";
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  long pid = 0;
  std::ifstream(base + ".pid") >> pid;
  ASSERT_GT(pid, 0);
  ::kill(static_cast<pid_t>(pid), SIGKILL);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_FALSE(fs::exists(killed + "/loose/state.drpk"))
      << "the stage finished before the kill; make it longer";

  ASSERT_EQ(std::system((command(killed) + " > " + base + "-resumed.log 2>&1").c_str()), 0);
  std::ifstream log(base + "-resumed.log");
  const std::string text((std::istreambuf_iterator<char>(log)), {});
  EXPECT_NE(text.find("resuming from the checkpoint"), std::string::npos) << text;
  // The resumed deposition was not placed in this process, yet it states its cost (and its
  // progress lines their expected stop): the seed places it again for the estimate.
  EXPECT_NE(text.find("estimate: "), std::string::npos) << text;

  const Checkpoint a = read_checkpoint(base + "/straight/loose/state.drpk");
  const Checkpoint b = read_checkpoint(killed + "/loose/state.drpk");
  ASSERT_EQ(a.specimen.particles.size(), b.specimen.particles.size());
  EXPECT_EQ(a.specimen.steps, b.specimen.steps);
  EXPECT_EQ(a.specimen.particles.position, b.specimen.particles.position);
  EXPECT_FALSE(fs::exists(ckpt));  // a finished stage removes its checkpoint
  fs::remove_all(base);
}

// Starts `cmd` in the background; returns its pid once `ready` exists. Its exit code lands in
// `rc_file` when it ends (it is a grandchild of this process, so it is not waited for here).
long start_in_background(const std::string& cmd, const std::string& dir, const std::string& ready) {
  const std::string job = "(" + cmd + " & echo $! > " + dir + "/pid; wait $!; echo $? > " + dir + "/rc) &";
  if (std::system(job.c_str()) != 0) return 0;
  // Up to 2 minutes: on a machine busy with other runs the stages before `ready` take several
  // times their idle 10 s, and a signal sent before it tests nothing.
  for (int k = 0; k < 2400 && !fs::exists(ready); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  long pid = 0;
  std::ifstream(dir + "/pid") >> pid;
  return pid;
}

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

int exit_code(const std::string& dir) {
  for (int k = 0; k < 1200 && !fs::exists(dir + "/rc"); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  return std::stoi(text_of(dir + "/rc"));
}

TEST(Resume, SigintWritesACheckpointAndExitsWithAMessageAndTheRerunResumes) {
  const std::string base =
      fs::temp_directory_path().string() + "/drpack-sigint-" + std::to_string(::getpid());
  fs::remove_all(base);
  fs::create_directories(base);
  // The stage is signalled after its first regular checkpoint; the state it stops in is the one
  // the signal's checkpoint holds, which the rerun resumes from.
  const std::string run = command(base + "/out") + " > " + base + "/first.log 2>&1";
  const long pid = start_in_background(run, base, base + "/out/loose/checkpoint.drpk");
  ASSERT_GT(pid, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_FALSE(fs::exists(base + "/rc")) << "the stage finished before the signal; make it longer";
  ::kill(static_cast<pid_t>(pid), SIGINT);
  EXPECT_EQ(exit_code(base), 130);
  const std::string log = text_of(base + "/first.log");
  EXPECT_NE(log.find("interrupted"), std::string::npos) << log;
  EXPECT_NE(log.find("checkpoint is written"), std::string::npos) << log;
  EXPECT_TRUE(fs::exists(base + "/out/loose/checkpoint.drpk"));
  EXPECT_FALSE(fs::exists(base + "/out/loose/state.drpk"));

  ASSERT_EQ(std::system((command(base + "/out") + " > " + base + "/second.log 2>&1").c_str()), 0);
  EXPECT_NE(text_of(base + "/second.log").find("resuming from the checkpoint"), std::string::npos);
  EXPECT_TRUE(fs::exists(base + "/out/loose/state.drpk"));
  fs::remove_all(base);
}

TEST(Resume, SigtermInTheSweepStopsTheRunningCompactionAndStartsNoOther) {
  const std::string base = fs::temp_directory_path().string() + "/drpack-sweep-" + std::to_string(::getpid());
  fs::remove_all(base);
  fs::create_directories(base);
  const std::string out = base + "/out";
  const std::string run = std::string("OMP_NUM_THREADS=1 ") + DRPACK_BINARY +
                          " calibrate " DRPACK_SOURCE_DIR "/tests/regression/data/resume.toml -o " + out +
                          " > " + base + "/first.log 2>&1";
  const long pid = start_in_background(run, base, out + "/compact/mu_0.000000/checkpoint.drpk");
  ASSERT_GT(pid, 0);
  ::kill(static_cast<pid_t>(pid), SIGTERM);
  EXPECT_EQ(exit_code(base), 130) << text_of(base + "/first.log");
  int started = 0;
  for (const auto& e : fs::directory_iterator(out + "/compact"))
    started += fs::exists(e.path() / "checkpoint.drpk");
  EXPECT_EQ(started, 1) << "compactions begun after the signal";
  EXPECT_NE(text_of(base + "/first.log").find("compact mu=0.0000 stopped at"), std::string::npos)
      << text_of(base + "/first.log");
  fs::remove_all(base);
}

TEST(Resume, ASecondRunIntoTheSameFolderIsRefusedWhileTheFirstRuns) {
  const std::string base = fs::temp_directory_path().string() + "/drpack-lock-" + std::to_string(::getpid());
  fs::remove_all(base);
  fs::create_directories(base);
  const std::string run = command(base + "/out") + " > " + base + "/first.log 2>&1";
  const long pid = start_in_background(run, base, base + "/out/loose/checkpoint.drpk");
  ASSERT_GT(pid, 0);
  const int rc = std::system((command(base + "/out") + " > " + base + "/second.log 2>&1").c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  EXPECT_NE(text_of(base + "/second.log").find("another drpack run"), std::string::npos)
      << text_of(base + "/second.log");
  ::kill(static_cast<pid_t>(pid), SIGKILL);
  exit_code(base);
  fs::remove_all(base);
}

}  // namespace
}  // namespace drpack
