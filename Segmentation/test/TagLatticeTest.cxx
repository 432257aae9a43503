// The end-diastolic tag lattice fitted to crossings whose lattice is known: it recovers the
// lattice through noise and a few crossings Newton put off it, and refuses tags that bent.
#include "tagmesh/segmentation/TagLattice.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tagmesh;

namespace {

// Crossings of two families 4.3 px apart at 27 and 117 degrees, through (40.2, 38.7), in a
// disc of radius 22: the exact lattice and its (i, j).
struct Grid {
  std::vector<Eigen::Vector2d> points;
  std::vector<Eigen::Vector2i> ij;
  TagFamily a{4.3, 27}, b{4.3, 117};
  Eigen::Vector2d at(double i, double j) const
  {
    double ku, kv, lu, lv;
    waveVector(a, ku, kv);
    waveVector(b, lu, lv);
    Eigen::Matrix2d K;
    K << ku, kv, lu, lv; // pixels to line coordinates
    return Eigen::Vector2d(40.2, 38.7) + K.inverse() * Eigen::Vector2d(i, j);
  }
};

Grid grid()
{
  Grid g;
  for (int i = -8; i <= 8; ++i)
    for (int j = -8; j <= 8; ++j)
      if ((g.at(i, j) - Eigen::Vector2d(40.2, 38.7)).norm() < 22) {
        g.points.push_back(g.at(i, j));
        g.ij.emplace_back(i, j);
      }
  return g;
}

double noise(unsigned& s)
{
  s = s * 1103515245u + 12345u;
  return ((s >> 8) % 2001) / 1000.0 - 1.0; // [-1, 1]
}

} // namespace

TEST(TagLattice, RecoversTheLatticeThroughNoiseAndCrossingsOffIt)
{
  const Grid g = grid();
  ASSERT_GT(g.points.size(), 60u);
  for (unsigned seed = 1; seed <= 10; ++seed) {
    unsigned s = seed;
    std::vector<Eigen::Vector2d> found = g.points;
    for (Eigen::Vector2d& p : found)
      p += 0.12 * Eigen::Vector2d(noise(s), noise(s)); // about 0.1 px rms, as Newton at SNR 15
    for (int k : {3, 17, 40})
      found[k] += Eigen::Vector2d(0.9, -0.6); // pulled off by the blood
    // Each lattice point within 0.06 px of the truth, where each crossing found is 0.1 off.
    const auto l = fitTagLattice(found, g.a, g.b);
    ASSERT_TRUE(l) << "seed " << seed;
    EXPECT_EQ(l->count, static_cast<int>(found.size()) - 3) << "seed " << seed;
    EXPECT_LT(l->rms, 0.12) << "seed " << seed;
    // Numbered from its own lines, the lattice may count from another crossing: each
    // crossing's lattice point is the one nearest it.
    const Eigen::Matrix2d toIndex = l->map.leftCols<2>().inverse();
    for (std::size_t k = 0; k < g.points.size(); ++k) {
      const Eigen::Vector2d ij = toIndex * (found[k] - l->map.col(2));
      const Eigen::Vector2d lp = l->at(static_cast<int>(std::lround(ij.x())), static_cast<int>(std::lround(ij.y())));
      EXPECT_LT((lp - g.points[k]).norm(), 0.06) << "seed " << seed << " crossing " << k;
    }
  }
}

TEST(TagLattice, TagsThatBentSinceTheyWereLaidAreNoLattice)
{
  const Grid g = grid();
  std::vector<Eigen::Vector2d> bent;
  for (const Eigen::Vector2d& p : g.points) {
    const Eigen::Vector2d d = p - Eigen::Vector2d(40.2, 38.7);
    bent.push_back(p + 0.004 * d.squaredNorm() * d.normalized()); // up to 1.9 px at the rim
  }
  EXPECT_FALSE(fitTagLattice(bent, g.a, g.b)); // within 0.25 px rms of a lattice, but bent
  std::vector<Eigen::Vector2d> noisy = g.points;  // as far off, by noise alone: a lattice
  unsigned s = 7;
  for (Eigen::Vector2d& p : noisy)
    p += 0.3 * Eigen::Vector2d(noise(s), noise(s));
  EXPECT_TRUE(fitTagLattice(noisy, g.a, g.b));
  EXPECT_FALSE(fitTagLattice({g.points.begin(), g.points.begin() + 5}, g.a, g.b)); // too few
}
