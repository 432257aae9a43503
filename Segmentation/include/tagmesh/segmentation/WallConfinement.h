#pragma once
// The tag modulation seen by the muscle's crossings only. Near the wall's edges the Gabor
// window at a crossing reaches over tags that do not move with the heart (the chest wall
// outside the epicardium, fading tags in the blood): in systole they pull the phase off the
// muscle's own crossing, and markers within a pixel or two of the edge are lost.
#include "tagmesh/segmentation/Contour2D.h"
#include "tagmesh/segmentation/FloatImage.h"

namespace tagmesh {

/// `modulation` with every pixel outside the wall replaced by the mean of the pixels inside
/// it (so the edge of the wall adds no step of its own). The wall is the pixels OpenCV fills
/// for the epicardium (centres inside it, and those its outline passes through: up to about
/// 0.8 px beyond) less those it fills for the endocardium, so it lies up to half a pixel or so
/// outwards of the contours' own inside test; that is the wall the sweep measured. An empty
/// endocardium keeps the whole disc (the apical cap); an empty epicardium, or no pixel in the
/// wall, returns the image unchanged.
FloatImage confinedToWall(const FloatImage& modulation, const Contour2D& endo, const Contour2D& epi);

} // namespace tagmesh
