#pragma once
// The tag modulation seen by the muscle's crossings only. Near the wall's edges the Gabor
// window at a crossing reaches over tags that do not move with the heart (the chest wall
// outside the epicardium, fading tags in the blood): in systole they pull the phase off the
// muscle's own crossing, and markers within a pixel or two of the edge are lost.
#include "tagmesh/segmentation/Contour2D.h"
#include "tagmesh/segmentation/FloatImage.h"

namespace tagmesh {

/// `modulation` with every pixel outside the wall replaced by the mean of the pixels inside
/// it (so the edge of the wall adds no step of its own). The wall is the pixels whose centres
/// lie inside the epicardium and outside the endocardium, as insideMyocardium (TagCrossings.h)
/// decides for the markers. An empty endocardium keeps the whole disc (the apical cap); an
/// empty epicardium, or no pixel in the wall, returns the image unchanged.
FloatImage confinedToWall(const FloatImage& modulation, const Contour2D& endo, const Contour2D& epi);

/// The image divided by its de-tagged version (floored at 5 % of its maximum): the tag
/// modulation alone, so that edges of the anatomy (bright blood against the wall) do not
/// pull the Gabor phase near the boundaries.
FloatImage tagModulation(const FloatImage& image, const FloatImage& detagged);

/// The tag modulation of the wall alone: `image` divided by the wall's own level (the
/// de-tagged image averaged over the wall's pixels only, Gaussian weights of `sigma` px),
/// then confined to the wall as above. Divided by the de-tagged image itself, whose edges are
/// blurred across the tags, the wall's pixels next to brighter blood or fat dipped and those
/// next to darker lung rose: an edge of the modulation's own whose Gabor response pulled the
/// crossings near the wall's edges towards its middle. An empty epicardium, or no pixel in
/// the wall, gives tagModulation.
FloatImage wallModulation(const FloatImage& image, const FloatImage& detagged, const Contour2D& endo,
                          const Contour2D& epi, double sigma);

} // namespace tagmesh
