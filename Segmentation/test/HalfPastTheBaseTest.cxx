// The half level in time: a wall level that falls from 1 to the level above the base and back
// is left out where it lies under half way between the two, beside frames already left out.
#include "tagmesh/segmentation/HalfPastTheBase.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace tagmesh;

namespace {

// A slab the base crosses and recrosses: level 1 - (1 - above) * (fraction of the slab past the
// base), the fraction a clipped ramp from 0 at frame `from` to 1 over `ramp` frames and back.
std::vector<double> crossing(int frames, double above, double from, double ramp, double to)
{
  std::vector<double> out;
  for (int f = 0; f < frames; ++f) {
    const double past = std::clamp(std::min(f - from, to - f) / ramp, 0.0, 1.0);
    out.push_back(1 - (1 - above) * past);
  }
  return out;
}

std::vector<bool> under(const std::vector<double>& level, double threshold)
{
  std::vector<bool> out;
  for (double x : level)
    out.push_back(x < threshold);
  return out;
}

} // namespace

TEST(HalfPastTheBase, TheRunGrowsToTheFramesMoreThanHalfPastTheBase)
{
  // Above the base 0.66: half past at 0.83. Left out under 0.8 (more than 0.59 of the slab
  // past): frames 5-13; frame 4 is 0.52 past (0.82), taken in, frame 14 0.33 past (0.89), not.
  const std::vector<double> level = crossing(20, 0.66, 2.45, 3, 15);
  const std::vector<bool> leftOut = under(level, 0.8);
  const std::vector<bool> open(20, true);
  ASSERT_FALSE(leftOut[4]);
  ASSERT_TRUE(leftOut[5] && leftOut[13] && !leftOut[14]);
  EXPECT_EQ(halfPastTheBase(level, leftOut, open, 0.75), (std::vector<int>{4}));
  // Both sides when both lie past half.
  const std::vector<double> symmetric = crossing(20, 0.66, 2.45, 3, 15.55);
  EXPECT_EQ(halfPastTheBase(symmetric, under(symmetric, 0.8), open, 0.75), (std::vector<int>{4, 14}));
}

TEST(HalfPastTheBase, ShallowRunsDrawnFramesAndTheCycleEdge)
{
  // A run whose darkest is not under `deepest` does not give the level above the base.
  const std::vector<double> shallow = crossing(20, 0.76, 2.45, 3, 15);
  ASSERT_TRUE(under(shallow, 0.8)[8]);
  EXPECT_TRUE(halfPastTheBase(shallow, under(shallow, 0.8), std::vector<bool>(20, true), 0.75).empty());
  // A frame the user drew (not open) stops the run.
  const std::vector<double> level = crossing(20, 0.66, 2.45, 3, 15);
  std::vector<bool> open(20, true);
  open[4] = false;
  EXPECT_TRUE(halfPastTheBase(level, under(level, 0.8), open, 0.75).empty());
  // The cycle wraps round: a run over frames 18-19 and 0-1 grows to frame 17 and frame 2.
  std::vector<double> wrapped(20, 1.0);
  for (int f : {17, 18, 19, 0, 1, 2})
    wrapped[f] = (f == 17 || f == 2) ? 0.6 : 0.4;
  EXPECT_EQ(halfPastTheBase(wrapped, under(wrapped, 0.5), std::vector<bool>(20, true), 0.75),
            (std::vector<int>{2, 17}));
  // Nothing left out: nothing taken in, and all left out: nothing to take in.
  EXPECT_TRUE(halfPastTheBase(wrapped, std::vector<bool>(20, false), std::vector<bool>(20, true), 0.75).empty());
  EXPECT_TRUE(halfPastTheBase(wrapped, std::vector<bool>(20, true), std::vector<bool>(20, true), 0.75).empty());
}
