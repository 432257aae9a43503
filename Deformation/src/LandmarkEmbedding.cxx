#include "tagmesh/deformation/LandmarkEmbedding.h"

#include "tagmesh/deformation/SurfaceDistance.h"
#include "tagmesh/segmentation/CsvTable.h"
#include "tagmesh/segmentation/Error.h"

namespace tagmesh {

EmbeddedLandmarks embedLandmarks(const std::vector<LandmarkPair>& pairs, const TriangleMesh& model,
                                 const std::string& source, double tolerance)
{
  const Eigen::Index n = static_cast<Eigen::Index>(pairs.size());
  Eigen::MatrixX3d modelPts(n, 3);
  EmbeddedLandmarks out;
  out.image.resize(n, 3);
  out.weight.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    modelPts.row(k) = pairs[k].model.transpose();
    out.image.row(k) = pairs[k].image.transpose();
    out.weight[k] = pairs[k].weight;
  }
  if (n > 0)
    out.weight /= out.weight.mean(); // a file's unit of weight must not change the balance against the shape
  const std::vector<SurfacePoint> closest = embedOnSurface(modelPts, model);
  for (Eigen::Index k = 0; k < n; ++k) {
    const LandmarkPair& p = pairs[k];
    const SurfacePoint sp = p.triangle >= 0 ? SurfacePoint::inTriangle(p.triangle, p.u, p.v) : closest[k];
    const Eigen::Vector3d at = surfacePointPositions({sp}, model).row(0).transpose(); // checks ids and ranges
    const double off = (at - p.model).norm();
    if (off > tolerance)
      throw Error(source + ": landmark id " + std::to_string(p.id) + " lies " + formatNumber(off, 3) +
                  " mm from the model surface (tolerance " + formatNumber(tolerance, 3) +
                  " mm): wrong model or coordinates");
    out.maxOffset = std::max(out.maxOffset, off);
    out.model.push_back(sp);
  }
  return out;
}

} // namespace tagmesh
