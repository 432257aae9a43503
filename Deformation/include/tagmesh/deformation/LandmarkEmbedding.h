#pragma once
// From landmarks.csv rows to what the deformation takes: each model point as a SurfacePoint
// of the model (its triangle + barycentric columns, or the closest point when absent) and
// the image points as a matrix. Model points farther than `tolerance` from the model are an
// error naming the landmark id: they belong to another model or another frame.
#include "tagmesh/deformation/SurfacePoints.h"
#include "tagmesh/segmentation/LandmarkTable.h"

#include <string>
#include <vector>

namespace tagmesh {

struct EmbeddedLandmarks {
  std::vector<SurfacePoint> model;
  Eigen::MatrixX3d image;
  Eigen::VectorXd weight; ///< the pairs' weights, scaled to a mean of 1
  double maxOffset = 0; ///< largest distance between a model_xyz and its embedded point, mm
};

EmbeddedLandmarks embedLandmarks(const std::vector<LandmarkPair>& pairs, const TriangleMesh& model,
                                 const std::string& source, double tolerance = 0.5);

} // namespace tagmesh
