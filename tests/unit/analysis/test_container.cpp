#include <gtest/gtest.h>

#include <cmath>

#include "drpack/analysis/container.hpp"
#include "drpack/core/units.hpp"

namespace drpack {
namespace {

Container mould(double diameter, double height) {
  Container c;
  c.shape = &cylinder_shape();
  c.lx = c.ly = diameter;
  c.lz = height;
  return c;
}

TEST(Container, ABoxIsItsSidesAndItsInsetBox) {
  const Container box{0.05, 0.04, 0.15};
  EXPECT_FALSE(box.shape->round());
  EXPECT_DOUBLE_EQ(box.cross_section(), 0.05 * 0.04);
  EXPECT_DOUBLE_EQ(box.side_gap({0.01, 0.03, 0.1}), 0.01);  // the y+ wall is 0.01 away, x- too
  EXPECT_DOUBLE_EQ(box.side_gap({0.02, 0.035, 0.1}), 0.005);
  const Box3 in = box.inset(0.005, 0.002, 0.1);
  EXPECT_DOUBLE_EQ(in.lo.x, 0.005);
  EXPECT_DOUBLE_EQ(in.hi.y, 0.035);
  EXPECT_DOUBLE_EQ(in.lo.z, 0.002);
}

TEST(Container, ACylinderIsACircleAndItsCoreTheInscribedSquare) {
  const Container c = mould(0.04, 0.08);
  EXPECT_NEAR(c.cross_section(), units::pi * 0.02 * 0.02, 1e-18);
  EXPECT_DOUBLE_EQ(c.side_gap({0.02, 0.02, 0.01}), 0.02);                  // on the axis
  EXPECT_NEAR(c.side_gap({0.02 + 0.012, 0.02 + 0.016, 0.0}), 0.0, 1e-15);  // on the wall (3-4-5)
  EXPECT_LT(c.side_gap({0.039, 0.039, 0.0}), 0.0);  // a corner of the bounding box is outside
  // The inset square's corners lie on the circle of radius R - margin: the largest square inside.
  const Box3 in = c.inset(0.004, 0.0, 0.05);
  for (const Vec3& corner : {in.lo, in.hi, Vec3{in.lo.x, in.hi.y, 0.0}})
    EXPECT_NEAR(c.side_gap(corner), 0.004, 1e-15);
  EXPECT_NEAR(in.hi.x - in.lo.x, std::sqrt(2.0) * 0.016, 1e-15);
}

}  // namespace
}  // namespace drpack
