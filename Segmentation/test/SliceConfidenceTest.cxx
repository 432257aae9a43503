// Slice confidence on stacks whose faults are known: ring contours on a straight stack are
// sure; one fault at a time (a low-contrast wall, a crescent cavity, a slice off the others'
// line, a wall three times too thick, a cavity three times the neighbours', an epicardium
// that jumps between frames) brings down its own term and no other.
#include "tagmesh/segmentation/SliceConfidence.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tagmesh;

namespace {

Contour2D circle(const Eigen::Vector2d& c, double r, int n = 96)
{
  Contour2D out;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * M_PI * k / n;
    out.points.emplace_back(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
  }
  return out;
}

// Five slices 10 mm apart along the normal, 1 mm pixels, a ring of radii 20 and 28 px in
// every frame, blood 100 and wall 40.
std::vector<SliceContoursOverCycle> stack(int frames = 6)
{
  std::vector<SliceContoursOverCycle> s(5);
  for (int i = 0; i < 5; ++i) {
    s[i].geometry.columns = s[i].geometry.rows = 128;
    s[i].geometry.origin = Eigen::Vector3d(0, 0, 10.0 * i);
    for (int f = 0; f < frames; ++f) {
      ShortAxisBoundary b;
      b.centre = Eigen::Vector2d(64, 64);
      b.endo = circle(b.centre, 20);
      b.epi = circle(b.centre, 28);
      b.bloodLevel = 100;
      b.wallLevel = 40;
      s[i].frames.push_back(b);
      s[i].kept.push_back(true);
    }
  }
  return s;
}

void expectSure(const SliceConfidence& c, const std::string& except, int slice)
{
  const std::pair<const char*, double> terms[] = {{"contrast", c.contrast},
                                                  {"shape", c.shape},
                                                  {"centre line", c.centreLine},
                                                  {"neighbours", c.neighbours},
                                                  {"temporal", c.temporal}};
  for (const auto& [name, value] : terms)
    if (name != except)
      EXPECT_DOUBLE_EQ(value, 1.0) << "slice " << slice << " " << name;
}

} // namespace

TEST(SliceConfidence, RingsOnAStraightStackAreSure)
{
  for (const SliceConfidence& c : shortAxisConfidence(stack(), 0)) {
    EXPECT_DOUBLE_EQ(c.value(), 1.0);
    expectSure(c, "", 0);
  }
}

TEST(SliceConfidence, EachFaultLowersItsOwnTerm)
{
  struct Case {
    const char* term;
    std::function<void(SliceContoursOverCycle&)> spoil;
  };
  const std::vector<Case> cases = {
      {"contrast", [](SliceContoursOverCycle& s) { for (auto& b : s.frames) b.wallLevel = 92; }},
      {"shape",
       [](SliceContoursOverCycle& s) {
         for (auto& b : s.frames) // a crescent: the endocardium bent in on one side
           for (std::size_t k = 0; k < b.endo.points.size(); ++k) {
             const Eigen::Vector2d d = b.endo.points[k] - b.centre;
             if (d.x() > 0)
               b.endo.points[k] = b.centre + Eigen::Vector2d(-0.9 * d.x() + 2, d.y());
           }
       }},
      {"centre line",
       [](SliceContoursOverCycle& s) {
         for (auto& b : s.frames) { // 20 px (20 mm) off the others' line, same shape
           for (auto* c : {&b.endo, &b.epi})
             for (auto& p : c->points)
               p.x() += 20;
         }
       }},
      {"neighbours", [](SliceContoursOverCycle& s) { for (auto& b : s.frames) b.epi = circle(b.centre, 20 + 3 * 8); }},
      {"neighbours", // the cavity took in a wall as thick as the others': 3.2 times their cavity
       [](SliceContoursOverCycle& s) {
         for (auto& b : s.frames) {
           b.endo = circle(b.centre, 36);
           b.epi = circle(b.centre, 44); // its area alone (2.5 times) would leave it sure (0.70)
         }
       }},
      {"temporal", [](SliceContoursOverCycle& s) { s.frames[3].epi = circle(s.frames[3].centre, 40); }},
  };
  for (const Case& c : cases) {
    auto slices = stack();
    c.spoil(slices[2]);
    const auto conf = shortAxisConfidence(slices, 0);
    EXPECT_LT(conf[2].value(), kLowConfidence) << c.term;
    EXPECT_STREQ(conf[2].weakest(), c.term);
    if (std::string(c.term) == "contrast" || std::string(c.term) == "temporal")
      expectSure(conf[2], c.term, 2); // the others also move the cavity or the wall

    for (int i : {0, 4}) // the ends are not compared with the spoilt slice alone
      EXPECT_GE(conf[i].value(), kLowConfidence) << c.term << " slice " << i;
  }
}

TEST(SliceConfidence, ASliceWithNoKeptFrameIsUnsureAndTwoSlicesAreNotCompared)
{
  auto slices = stack();
  slices[1].kept.assign(slices[1].kept.size(), false);
  EXPECT_EQ(shortAxisConfidence(slices, 0)[1].value(), 0.0);
  slices.resize(2);
  slices[1] = stack()[1];
  slices[1].geometry.origin.x() += 40; // far off, but two slices give no line to be off
  for (const SliceConfidence& c : shortAxisConfidence(slices, 0))
    EXPECT_DOUBLE_EQ(c.value(), 1.0);
}

TEST(SliceConfidence, AnApicalCapIsJudgedWithoutBloodOrWallThickness)
{
  // The last slice a disk of radius 20 px, its level the wall's: no pool to contrast with, no
  // wall thickness to compare. As a cap it is sure; as a slice found without a pool it is not.
  for (bool cap : {true, false}) {
    std::vector<SliceContoursOverCycle> s = stack();
    for (ShortAxisBoundary& b : s.back().frames) {
      b.endo = {};
      b.epi = circle(b.centre, 20);
      b.bloodLevel = b.wallLevel;
      b.apicalCap = cap;
    }
    const std::vector<SliceConfidence> c = shortAxisConfidence(s, 0);
    if (cap) {
      EXPECT_DOUBLE_EQ(c.back().value(), 1.0);
      for (int i = 0; i < 4; ++i)
        expectSure(c[i], "", i); // the others' wall median leaves the cap out
    } else {
      EXPECT_DOUBLE_EQ(c.back().contrast, 0.0);
      EXPECT_DOUBLE_EQ(c.back().neighbours, 0.0);
    }
  }
}
