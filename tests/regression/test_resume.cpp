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

#include "drpack/io/checkpoint.hpp"

namespace drpack {
namespace {

namespace fs = std::filesystem;

std::string command(const std::string& out) {
  return std::string("OMP_NUM_THREADS=1 ") + DRPACK_BINARY + " deposit " DRPACK_SOURCE_DIR
         "/tests/regression/data/resume.toml -o " + out;
}

TEST(Resume, KillNineThenRerunContinuesFromTheCheckpointBitwise) {
  const std::string base = fs::temp_directory_path().string() + "/drpack-resume-" + std::to_string(::getpid());
  fs::remove_all(base);
  ASSERT_EQ(std::system((command(base + "/straight") + " > " + base + "-straight.log 2>&1").c_str()), 0);

  const std::string killed = base + "/killed";
  const std::string start = command(killed) + " > " + base + "-killed.log 2>&1 & echo $! > " + base + ".pid";
  ASSERT_EQ(std::system(start.c_str()), 0);
  const std::string ckpt = killed + "/loose/checkpoint.drpk";
  for (int k = 0; k < 600 && !fs::exists(ckpt); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(fs::exists(ckpt)) << "no checkpoint was written";
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  long pid = 0;
  std::ifstream(base + ".pid") >> pid;
  ASSERT_GT(pid, 0);
  ::kill(static_cast<pid_t>(pid), SIGKILL);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_FALSE(fs::exists(killed + "/loose/state.drpk")) << "the stage finished before the kill; make it longer";

  ASSERT_EQ(std::system((command(killed) + " > " + base + "-resumed.log 2>&1").c_str()), 0);
  std::ifstream log(base + "-resumed.log");
  const std::string text((std::istreambuf_iterator<char>(log)), {});
  EXPECT_NE(text.find("resuming from the checkpoint"), std::string::npos) << text;

  const Checkpoint a = read_checkpoint(base + "/straight/loose/state.drpk");
  const Checkpoint b = read_checkpoint(killed + "/loose/state.drpk");
  ASSERT_EQ(a.system.particles.size(), b.system.particles.size());
  EXPECT_EQ(a.system.steps(), b.system.steps());
  EXPECT_EQ(a.system.particles.position, b.system.particles.position);
  EXPECT_FALSE(fs::exists(ckpt));  // a finished stage removes its checkpoint
  fs::remove_all(base);
}

}  // namespace
}  // namespace drpack
