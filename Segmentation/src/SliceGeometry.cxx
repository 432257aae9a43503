#include "tagmesh/segmentation/SliceGeometry.h"

#include "DirectionCosines.h"
#include "tagmesh/segmentation/Error.h"

#include <cmath>
#include <cstdio>

namespace tagmesh {

namespace detail {

std::string directionCosinesFault(const double row[3], const double column[3])
{
  const double nr = std::sqrt(row[0] * row[0] + row[1] * row[1] + row[2] * row[2]);
  const double nc = std::sqrt(column[0] * column[0] + column[1] * column[1] + column[2] * column[2]);
  const double dot = row[0] * column[0] + row[1] * column[1] + row[2] * column[2];
  const double tol = kDirectionCosineTolerance;
  // Written so that NaN fails too.
  if (std::abs(nr - 1) <= tol && std::abs(nc - 1) <= tol && std::abs(dot) <= tol)
    return {};
  char buf[160];
  std::snprintf(buf, sizeof buf, "|row| %.6g, |column| %.6g, row.column %.6g, expected 1, 1, 0 within %g", nr, nc, dot,
                tol);
  return buf;
}

} // namespace detail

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
  const std::string fault = detail::directionCosinesFault(g.rowDirection.data(), g.columnDirection.data());
  if (!fault.empty())
    throw Error(what + ": image orientation is not two unit, orthogonal direction cosines (" + fault + ")");
}

} // namespace tagmesh
