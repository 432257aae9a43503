#include "tagmesh/deformation/ThinPlateSpline.h"

#include "tagmesh/segmentation/Error.h"

#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkThinPlateSplineTransform.h>

namespace tagmesh {

TriangleMesh thinPlateSplineWarp(const TriangleMesh& mesh, const Eigen::MatrixX3d& source,
                                 const Eigen::MatrixX3d& target)
{
  if (source.rows() != target.rows())
    throw Error("thin-plate spline: " + std::to_string(source.rows()) + " source but " +
                std::to_string(target.rows()) + " target landmarks");
  if (source.rows() < 4)
    throw Error("thin-plate spline: at least 4 landmark pairs are needed");
  if (!source.allFinite() || !target.allFinite())
    throw Error("thin-plate spline: landmarks contain NaN or infinite coordinates");
  vtkNew<vtkPoints> s, t;
  s->SetDataTypeToDouble();
  t->SetDataTypeToDouble();
  for (Eigen::Index i = 0; i < source.rows(); ++i) {
    s->InsertNextPoint(source(i, 0), source(i, 1), source(i, 2));
    t->InsertNextPoint(target(i, 0), target(i, 1), target(i, 2));
  }
  vtkNew<vtkThinPlateSplineTransform> tps;
  tps->SetSourceLandmarks(s);
  tps->SetTargetLandmarks(t);
  tps->SetBasisToR();
  tps->Update();
  TriangleMesh out = mesh;
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) {
    double p[3] = {mesh.V(i, 0), mesh.V(i, 1), mesh.V(i, 2)}, q[3];
    tps->TransformPoint(p, q);
    out.V.row(i) << q[0], q[1], q[2];
  }
  if (!out.V.allFinite())
    throw Error("thin-plate spline: degenerate landmarks (coincident or coplanar), the warp is undefined");
  return out;
}

} // namespace tagmesh
