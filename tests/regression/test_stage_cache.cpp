// A rerun believes only what belongs to it: a stage's result.json is reused when it parses and
// names the inputs of the state beside it, a change of the measurement settings analyses the
// kept state again without rerunning the simulation, and lost files are written again.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include <nlohmann/json.hpp>

namespace drpack {
namespace {

namespace fs = std::filesystem;

struct StageRun {
  std::string log;
  nlohmann::json result;
};

// One deposition for the suite; each test starts from a copy of it.
class StageCache : public ::testing::Test {
 protected:
  static std::string root() {
    return fs::temp_directory_path().string() + "/drpack-cache-" + std::to_string(::getpid());
  }
  static void SetUpTestSuite() {
    StageCache first;
    first.base_ = root() + "/first";
    first.prepare();
    first.first_ = first.deposit();
    ASSERT_TRUE(first.recomputed(first.first_));
    shared_ = first.first_;
  }
  static void TearDownTestSuite() { fs::remove_all(root()); }
  void SetUp() override {
    base_ = root() + "/" + ::testing::UnitTest::GetInstance()->current_test_info()->name();
    prepare();
    fs::copy(root() + "/first/out", base_ + "/out", fs::copy_options::recursive);
    first_ = shared_;
  }
  void prepare() {
    fs::remove_all(base_);
    fs::create_directories(base_);
    std::ifstream in(DRPACK_SOURCE_DIR "/tests/regression/data/resume.toml");
    case_text_.assign(std::istreambuf_iterator<char>(in), {});
    case_text_ =
        std::regex_replace(case_text_, std::regex("\\.\\./\\.\\./\\.\\./data"), DRPACK_SOURCE_DIR "/data");
    write_case(case_text_);
  }
  void TestBody() override {}

  void write_case(const std::string& text) const { std::ofstream(base_ + "/case.toml") << text; }
  StageRun deposit() const {
    const std::string log = base_ + "/run.log";
    const std::string cmd = std::string("OMP_NUM_THREADS=1 ") + DRPACK_BINARY + " deposit " + base_ +
                            "/case.toml -o " + base_ + "/out > " + log + " 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0);
    std::ifstream l(log), r(result_path());
    StageRun run{std::string(std::istreambuf_iterator<char>(l), {}), nlohmann::json::parse(r)};
    return run;
  }
  std::string result_path() const { return base_ + "/out/loose/result.json"; }
  bool recomputed(const StageRun& r) const { return r.log.find("converged after") != std::string::npos; }

  std::string base_, case_text_;
  StageRun first_;
  static inline StageRun shared_;
};

TEST_F(StageCache, RecomputesAStageWhoseResultIsGarbageOrBelongsToOtherInputs) {
  const StageRun& first = first_;
  EXPECT_FALSE(recomputed(deposit()));  // unchanged inputs: reused

  std::ofstream(result_path()) << "{ not json";
  const StageRun after_garbage = deposit();
  EXPECT_TRUE(recomputed(after_garbage)) << after_garbage.log;
  EXPECT_NE(after_garbage.log.find("not reusing"), std::string::npos);
  EXPECT_EQ(after_garbage.result["porosity_for_dr"], first.result["porosity_for_dr"]);

  nlohmann::json foreign = first.result;
  foreign["inputs_hash"] = "0000000000000000";
  foreign["porosity_for_dr"] = 0.123;
  std::ofstream(result_path()) << foreign.dump();
  const StageRun after_foreign = deposit();
  EXPECT_TRUE(recomputed(after_foreign)) << after_foreign.log;
  EXPECT_EQ(after_foreign.result["porosity_for_dr"], first.result["porosity_for_dr"]);
}

TEST_F(StageCache, NewMeasurementSettingsAnalyseTheKeptStateWithoutRerunningIt) {
  const StageRun& first = first_;
  write_case(
      std::regex_replace(case_text_, std::regex("rev_dmax = \\[1.0, 2.0\\]"), "rev_dmax = [1.0, 1.5, 2.0]"));
  const StageRun again = deposit();
  EXPECT_FALSE(recomputed(again)) << again.log;
  EXPECT_NE(again.log.find("analysing"), std::string::npos) << again.log;
  EXPECT_EQ(again.result["steps"], first.result["steps"]);
  EXPECT_EQ(first.result["analysis"]["rev"].size(), 2u);
  EXPECT_EQ(again.result["analysis"]["rev"].size(), 3u);
}

TEST_F(StageCache, ANewCoreRecomputesTheStageSinceItsStopRuleTestsTheCore) {
  write_case(std::regex_replace(case_text_, std::regex("block_dmax = 0.6"), "block_dmax = 0.55"));
  const StageRun again = deposit();
  EXPECT_TRUE(recomputed(again)) << again.log;
}

TEST_F(StageCache, ALostSeriesIsWrittenAgain) {
  deposit();
  const std::string series = base_ + "/out/loose/series.csv";
  const auto size = fs::file_size(series);
  fs::remove(series);
  EXPECT_FALSE(recomputed(deposit()));
  ASSERT_TRUE(fs::exists(series));
  EXPECT_EQ(fs::file_size(series), size);
}

}  // namespace
}  // namespace drpack
