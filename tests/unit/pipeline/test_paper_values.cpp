// The report sets the paper's values beside a run's only for the paper's own cases: its box with
// grading U153, A, B or C.
#include <gtest/gtest.h>

#include "drpack/io/case_config.hpp"
#include "drpack/pipeline/paper_values.hpp"

namespace drpack {
namespace {

std::optional<PaperCase> paper_case_of(const char* example) {
  return paper_case(read_case_file(std::string(DRPACK_SOURCE_DIR "/examples/") + example));
}

TEST(PaperCase, ThePapersBoxWithItsGradingsIsItsCase) {
  const std::optional<PaperCase> u153 = paper_case_of("paper.toml");
  ASSERT_TRUE(u153);
  EXPECT_STREQ(u153->grading, "U153");
  ASSERT_TRUE(u153->densest);
  EXPECT_DOUBLE_EQ(u153->densest->porosity, 0.338);
  EXPECT_DOUBLE_EQ(u153->porosity_fit.c, 6.008);
  const std::optional<PaperCase> a = paper_case_of("grading_A_full.toml");
  ASSERT_TRUE(a);
  EXPECT_STREQ(a->grading, "A");
  EXPECT_FALSE(a->loose);  // section 3.5 reports the fits only
  EXPECT_DOUBLE_EQ(a->porosity_fit.a, 0.3763);
}

TEST(PaperCase, AnotherBoxOrGradingHasNoPaperValues) {
  EXPECT_FALSE(paper_case_of("reduced_box.toml"));  // U153 in a 5 x 5 x 15 cm box
  EXPECT_FALSE(paper_case_of("quick.toml"));        // a periodic cell
  EXPECT_FALSE(paper_case_of("grading_A.toml"));    // grading A in a reduced box
  CaseConfig c = read_case_file(DRPACK_SOURCE_DIR "/examples/paper.toml");
  c.grading_points.back().size *= 1.2;  // a wider grading in the paper's box
  EXPECT_FALSE(paper_case(c));
}

}  // namespace
}  // namespace drpack
