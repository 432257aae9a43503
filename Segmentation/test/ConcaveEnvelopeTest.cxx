// The trend a fading wall's level follows: the least concave function over the levels. On a
// concave series it is the series itself; across a dip it is the chord of the dip's edges;
// it is concave and never under a point, whatever the order of the dips.
#include "tagmesh/segmentation/ConcaveEnvelope.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tagmesh;

namespace {

std::vector<double> steps(int n)
{
  std::vector<double> x;
  for (int k = 0; k < n; ++k)
    x.push_back(k);
  return x;
}

double fading(double t) { return 300 - 150 * std::exp(-t / 8); }

} // namespace

TEST(ConcaveEnvelope, AConcaveSeriesIsItsOwnEnvelope)
{
  const std::vector<double> x = steps(20);
  std::vector<double> y;
  for (double t : x)
    y.push_back(fading(t));
  const std::vector<double> e = concaveEnvelope(x, y);
  ASSERT_EQ(e.size(), y.size());
  for (std::size_t k = 0; k < y.size(); ++k)
    EXPECT_NEAR(e[k], y[k], 1e-9) << k;
}

TEST(ConcaveEnvelope, ADipIsBridgedByTheChordOfItsEdges)
{
  const std::vector<double> x = steps(24);
  std::vector<double> y;
  for (double t : x)
    y.push_back(fading(t) * (t >= 6 && t <= 13 ? 0.6 : 1.0));
  const std::vector<double> e = concaveEnvelope(x, y);
  for (int k = 6; k <= 13; ++k) {
    const double chord = fading(5) + (fading(14) - fading(5)) * (k - 5) / 9.0;
    EXPECT_NEAR(e[k], chord, 1e-9) << k;
  }
  for (int k : {0, 3, 5, 14, 20, 23})
    EXPECT_NEAR(e[k], y[k], 1e-9) << k;
}

TEST(ConcaveEnvelope, IsConcaveAndNeverUnderAPointOnUnevenSteps)
{
  for (unsigned seed = 1; seed <= 20; ++seed) {
    std::vector<double> x, y;
    double t = 0;
    unsigned s = seed;
    for (int k = 0; k < 30; ++k) {
      s = s * 1103515245u + 12345u;
      t += 0.5 + (s >> 16) % 100 / 50.0;
      x.push_back(t);
      y.push_back(fading(t) * (0.5 + (s >> 8) % 100 / 200.0));
    }
    const std::vector<double> e = concaveEnvelope(x, y);
    for (std::size_t k = 0; k < x.size(); ++k)
      EXPECT_GE(e[k], y[k] - 1e-9) << "seed " << seed << " point " << k;
    for (std::size_t k = 1; k + 1 < x.size(); ++k) {
      const double left = (e[k] - e[k - 1]) / (x[k] - x[k - 1]), right = (e[k + 1] - e[k]) / (x[k + 1] - x[k]);
      EXPECT_LE(right, left + 1e-9) << "seed " << seed << " point " << k;
    }
  }
}

TEST(ConcaveEnvelope, OneOrNoPoint)
{
  EXPECT_TRUE(concaveEnvelope({}, {}).empty());
  EXPECT_EQ(concaveEnvelope({3}, {7}), std::vector<double>{7});
}
