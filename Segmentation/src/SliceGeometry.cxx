#include "tagmesh/segmentation/SliceGeometry.h"

#include "tagmesh/segmentation/Error.h"

#include <cmath>

namespace tagmesh {

void validateSliceGeometry(const SliceGeometry& g, const std::string& what)
{
  if (g.columns <= 0 || g.rows <= 0)
    throw Error(what + ": image size must be positive, found " + std::to_string(g.columns) + "x" +
                std::to_string(g.rows));
  for (double s : {g.columnSpacing, g.rowSpacing, g.thickness})
    if (!(std::isfinite(s) && s > 0))
      throw Error(what + ": pixel spacing and slice thickness must be positive and finite");
  if (!g.origin.allFinite())
    throw Error(what + ": image position is not finite");
  const double tol = 1e-4;
  if (std::abs(g.rowDirection.norm() - 1) > tol || std::abs(g.columnDirection.norm() - 1) > tol ||
      std::abs(g.rowDirection.dot(g.columnDirection)) > tol)
    throw Error(what + ": image orientation must be two orthonormal direction cosines");
}

} // namespace tagmesh
