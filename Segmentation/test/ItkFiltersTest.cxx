// The ITK filter classes of tag analysis on an analytic grid-tagged slice with real geometry:
// they keep the geometry, give what the free functions give, and refuse what they cannot do.
#include "tagmesh/segmentation/GaborTagImageFilter.h"
#include "tagmesh/segmentation/TagSuppressionImageFilter.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tagmesh;

namespace {

using InputImage = itk::Image<unsigned short, 2>;
using OutputImage = itk::Image<float, 2>;
constexpr double kPixel = 1.25;           // mm
constexpr double kTagSpacing = 6.25;      // mm: 5 pixels
constexpr double kU0 = 40.2, kV0 = 47.9;  // a crossing of the two families, pixels

InputImage::SpacingType spacing(double x, double y)
{
  InputImage::SpacingType s;
  s[0] = x;
  s[1] = y;
  return s;
}

// 1-1 SPAMM-like grid at 45 and 135 degrees, dark centre lines through (kU0, kV0).
InputImage::Pointer taggedSlice(int n = 96)
{
  auto image = InputImage::New();
  image->SetRegions(InputImage::RegionType({{0, 0}}, {{static_cast<itk::SizeValueType>(n), static_cast<itk::SizeValueType>(n)}}));
  image->Allocate();
  image->SetSpacing(spacing(kPixel, kPixel));
  InputImage::PointType origin;
  origin[0] = -60.0;
  origin[1] = 12.5;
  image->SetOrigin(origin);
  InputImage::DirectionType d;
  d[0][0] = 0.6; d[0][1] = -0.8; d[1][0] = 0.8; d[1][1] = 0.6; // rotated slice axes
  image->SetDirection(d);
  for (int v = 0; v < n; ++v)
    for (int u = 0; u < n; ++u) {
      double m = 400;
      for (double a : {45.0, 135.0}) {
        double ku, kv;
        waveVector({kTagSpacing / kPixel, a}, ku, kv);
        m *= std::abs(std::sin(M_PI * (ku * (u - kU0) + kv * (v - kV0))));
      }
      image->SetPixel({{u, v}}, static_cast<unsigned short>(std::lround(m + 100)));
    }
  return image;
}

void expectSameGeometry(const InputImage* a, const OutputImage* b)
{
  EXPECT_EQ(a->GetLargestPossibleRegion(), b->GetLargestPossibleRegion());
  EXPECT_EQ(a->GetSpacing(), b->GetSpacing());
  EXPECT_EQ(a->GetOrigin(), b->GetOrigin());
  EXPECT_EQ(a->GetDirection(), b->GetDirection());
}

} // namespace

TEST(GaborTagImageFilter, GivesTheFreeFunctionsResponseWithTheSliceGeometry)
{
  const auto slice = taggedSlice();
  using Filter = GaborTagImageFilter<InputImage>;
  auto filter = Filter::New();
  filter->SetInput(slice);
  filter->SetTagSpacing(kTagSpacing * 1.1); // nominal off by 10 %: the sweep covers it
  filter->SetTagAngle(48.0);
  filter->Update();
  for (OutputImage* out : {filter->GetMagnitudeOutput(), filter->GetPhaseOutput(), filter->GetCentreLineOutput()})
    expectSameGeometry(slice, out);

  const auto free = gaborTagResponses(toFloatImage(slice.GetPointer()), {{kTagSpacing * 1.1 / kPixel, 48.0}});
  const OutputImage* phase = filter->GetPhaseOutput();
  const OutputImage* magnitude = filter->GetMagnitudeOutput();
  for (int v = 0; v < 96; v += 7)
    for (int u = 0; u < 96; u += 5) {
      EXPECT_FLOAT_EQ(phase->GetPixel({{u, v}}), free[0].phase.at(u, v));
      EXPECT_FLOAT_EQ(magnitude->GetPixel({{u, v}}), free[0].magnitude.at(u, v));
    }
  // On the 45-degree line through the crossing, away from the border, the phase is pi.
  for (double t : {-8.0, 0.0, 8.0}) {
    const int u = static_cast<int>(std::lround(kU0 + t * M_SQRT1_2));
    const int v = static_cast<int>(std::lround(kV0 + t * M_SQRT1_2));
    const double d = (u - kU0) * -M_SQRT1_2 + (v - kV0) * M_SQRT1_2; // offset across the line, pixels
    const double expected = M_PI + 2 * M_PI * d / (kTagSpacing / kPixel);
    EXPECT_NEAR(std::remainder(phase->GetPixel({{u, v}}) - expected, 2 * M_PI), 0.0, 0.08) << u << " " << v;
  }
}

TEST(GaborTagImageFilter, RefusesNonSquarePixelsAndAMissingSpacing)
{
  auto slice = taggedSlice(48);
  auto filter = GaborTagImageFilter<InputImage>::New();
  filter->SetInput(slice);
  EXPECT_THROW(filter->Update(), itk::ExceptionObject); // TagSpacing not set
  filter->SetTagSpacing(kTagSpacing);
  slice->SetSpacing(spacing(1.25, 1.5));
  EXPECT_THROW(filter->Update(), itk::ExceptionObject);
  slice->SetSpacing(spacing(1.25, 1.25));
  filter->SetTagSpacing(2.0); // 1.6 pixels: beyond the sampling limit
  EXPECT_THROW(filter->Update(), itk::ExceptionObject);
}

TEST(TagSuppressionImageFilter, RemovesTheGridAndKeepsTheMeanAndGeometry)
{
  const auto slice = taggedSlice();
  auto filter = TagSuppressionImageFilter<InputImage>::New();
  filter->SetInput(slice);
  filter->AddTagFamily(kTagSpacing, 45.0);
  filter->AddTagFamily(kTagSpacing, 135.0);
  filter->Update();
  expectSameGeometry(slice, filter->GetOutput());
  // Inner region (border effects aside): the pattern swung 400 from line centre to square
  // centre; what is left are its higher harmonics (not notched), around the unchanged mean.
  double lo = 1e9, hi = -1e9, sumIn = 0, sumOut = 0;
  int n = 0;
  for (int v = 20; v < 76; ++v)
    for (int u = 20; u < 76; ++u, ++n) {
      const double b = filter->GetOutput()->GetPixel({{u, v}});
      lo = std::min(lo, b);
      hi = std::max(hi, b);
      sumIn += slice->GetPixel({{u, v}});
      sumOut += b;
    }
  EXPECT_LT(hi - lo, 0.25 * 400);
  EXPECT_NEAR(sumOut / n, sumIn / n, 0.02 * sumIn / n);

  // No families: the image passes through.
  filter->ClearTagFamilies();
  filter->Update();
  EXPECT_FLOAT_EQ(filter->GetOutput()->GetPixel({{33, 21}}), slice->GetPixel({{33, 21}}));
}
