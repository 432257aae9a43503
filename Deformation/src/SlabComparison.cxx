#include "tagmesh/deformation/SlabComparison.h"

#include "tagmesh/deformation/BoxTetMesh.h"
#include "tagmesh/deformation/ConstrainedBlocks.h"
#include "tagmesh/deformation/FemExport.h"
#include "tagmesh/deformation/Laplacian.h"
#include "tagmesh/deformation/MeshConnectivity.h"
#include "tagmesh/deformation/MeshMeasures.h"
#include "tagmesh/deformation/TetMeshing.h"
#include "tagmesh/deformation/VolumeLaplacianDeformation.h"
#include "tagmesh/segmentation/Error.h"

#include <Eigen/Geometry>
#include <Eigen/SparseLU>

#include <cmath>
#include <map>

namespace tagmesh {
namespace {

// Surface variant: the boundary triangles alone, L d = 0 (single) or L^T L d = 0 (bi) on the
// free surface vertices, with the surface Laplacian `L` (row-normalised, not symmetric).
Eigen::MatrixX3d surfaceDisplacement(const Eigen::SparseMatrix<double>& L, bool bi, const std::vector<int>& constrained,
                                     const Eigen::MatrixX3d& dc)
{
  const Eigen::Index n = L.rows();
  const Eigen::SparseMatrix<double> K = bi ? Eigen::SparseMatrix<double>(L.transpose() * L) : L;
  const ConstrainedBlocks blocks = constrainedBlocks(K, constrained);
  const std::vector<int>& free = blocks.free;
  const Eigen::SparseMatrix<double>& A = blocks.ff;
  const Eigen::SparseMatrix<double>& B = blocks.fc;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(A);
  if (lu.info() != Eigen::Success)
    throw Error("slab comparison: surface system is singular");
  const Eigen::MatrixXd df = lu.solve(Eigen::MatrixXd(-(B * dc)));
  Eigen::MatrixX3d d = Eigen::MatrixX3d::Zero(n, 3);
  for (std::size_t k = 0; k < constrained.size(); ++k)
    d.row(constrained[k]) = dc.row(static_cast<Eigen::Index>(k));
  for (std::size_t k = 0; k < free.size(); ++k)
    d.row(free[k]) = df.row(static_cast<Eigen::Index>(k));
  return d;
}

} // namespace

std::vector<SlabResult> slabComparison(const SlabOptions& o)
{
  const TetMesh rest = boxTetMesh(o.size, o.cells);
  const Eigen::MatrixX3i faces = boundaryFaces(rest);
  const double eps = 1e-9 * o.size.maxCoeff();
  const double cx = 0.5 * o.size.x(), cy = 0.5 * o.size.y(), top = o.size.z();
  auto inHandle = [&](const Eigen::Vector3d& p) {
    return std::abs(p.x() - cx) <= o.handleHalfWidth + eps && std::abs(p.y() - cy) <= o.handleHalfWidth + eps;
  };
  // Constraints: both short ends fixed, the top patch lifted.
  std::vector<int> constrained;
  std::vector<Eigen::Vector3d> lifts;
  for (Eigen::Index i = 0; i < rest.V.rows(); ++i) {
    const Eigen::Vector3d p = rest.V.row(i);
    if (p.x() < eps || p.x() > o.size.x() - eps) {
      constrained.push_back(static_cast<int>(i));
      lifts.push_back(Eigen::Vector3d::Zero());
    } else if (std::abs(p.z() - top) < eps && inHandle(p)) {
      constrained.push_back(static_cast<int>(i));
      lifts.push_back(Eigen::Vector3d(0, 0, o.lift));
    }
  }
  Eigen::MatrixX3d dc(constrained.size(), 3);
  for (std::size_t k = 0; k < lifts.size(); ++k)
    dc.row(static_cast<Eigen::Index>(k)) = lifts[k].transpose();

  // The boundary surface as its own mesh (vertex ids compacted).
  std::map<int, int> toSurface;
  std::vector<int> fromSurface;
  TriangleMesh surfaceRest;
  surfaceRest.F.resize(faces.rows(), 3);
  for (Eigen::Index f = 0; f < faces.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      auto it = toSurface.find(faces(f, k));
      if (it == toSurface.end()) {
        it = toSurface.emplace(faces(f, k), static_cast<int>(fromSurface.size())).first;
        fromSurface.push_back(faces(f, k));
      }
      surfaceRest.F(f, k) = it->second;
    }
  surfaceRest.V.resize(static_cast<Eigen::Index>(fromSurface.size()), 3);
  for (std::size_t i = 0; i < fromSurface.size(); ++i)
    surfaceRest.V.row(static_cast<Eigen::Index>(i)) = rest.V.row(fromSurface[i]);
  // Surface editing with the top face as the region of interest (Laplacian surface editing's
  // usual set-up): the handle moves, the rest of the top follows, every other boundary vertex
  // (ends, sides, bottom) stays where it is.
  std::vector<int> surfaceConstrained;
  std::vector<Eigen::RowVector3d> surfaceLifts;
  std::vector<bool> isConstrained(rest.V.rows(), false);
  for (std::size_t k = 0; k < constrained.size(); ++k) {
    surfaceConstrained.push_back(toSurface.at(constrained[k]));
    surfaceLifts.push_back(dc.row(static_cast<Eigen::Index>(k)));
    isConstrained[constrained[k]] = true;
  }
  for (std::size_t i = 0; i < fromSurface.size(); ++i)
    if (!isConstrained[fromSurface[i]] && std::abs(rest.V(fromSurface[i], 2) - top) > eps) {
      surfaceConstrained.push_back(static_cast<int>(i));
      surfaceLifts.push_back(Eigen::RowVector3d::Zero());
    }
  Eigen::MatrixX3d surfaceDc(surfaceLifts.size(), 3);
  for (std::size_t k = 0; k < surfaceLifts.size(); ++k)
    surfaceDc.row(static_cast<Eigen::Index>(k)) = surfaceLifts[k];
  const Eigen::SparseMatrix<double> Lsurf =
      o.uniformSurfaceWeights ? MeshConnectivity::build(surfaceRest.F, surfaceRest.V.rows())->L
                              : cotangentLaplacian(surfaceRest);

  const double restVolume = enclosedVolume(surfaceRest);
  auto finish = [&](SlabResult& r) {
    r.surface = surfaceRest;
    for (std::size_t i = 0; i < fromSurface.size(); ++i)
      r.surface.V.row(static_cast<Eigen::Index>(i)) = r.tets.V.row(fromSurface[i]);
    r.volumeChangePercent = 100 * (enclosedVolume(r.surface) - restVolume) / restVolume;
    double lift = 0;
    int n = 0;
    for (Eigen::Index i = 0; i < rest.V.rows(); ++i) {
      const Eigen::Vector3d p = rest.V.row(i);
      if (p.z() < eps && inHandle(p)) {
        lift += r.tets.V(i, 2) - p.z();
        ++n;
      }
    }
    r.bottomLift = n ? lift / n : 0;
    r.invertedTets = tetQuality(r.tets).inverted;
    // Top faces: boundary faces lying in z = top at rest; max angle between neighbours.
    std::map<std::pair<int, int>, std::vector<Eigen::Vector3d>> edgeNormals;
    for (Eigen::Index f = 0; f < faces.rows(); ++f) {
      bool onTop = true;
      for (int k = 0; k < 3; ++k)
        onTop = onTop && std::abs(rest.V(faces(f, k), 2) - top) < eps;
      if (!onTop)
        continue;
      const Eigen::Vector3d a = r.tets.V.row(faces(f, 0)), b = r.tets.V.row(faces(f, 1)), c = r.tets.V.row(faces(f, 2));
      const Eigen::Vector3d nrm = (b - a).cross(c - a).normalized();
      for (int k = 0; k < 3; ++k)
        edgeNormals[std::minmax(faces(f, k), faces(f, (k + 1) % 3))].push_back(nrm);
    }
    for (const auto& [edge, ns] : edgeNormals)
      if (ns.size() == 2)
        r.maxTopNormalAngleDeg =
            std::max(r.maxTopNormalAngleDeg, std::acos(std::clamp(ns[0].dot(ns[1]), -1.0, 1.0)) * 180.0 / M_PI);
  };

  std::vector<SlabResult> out;
  for (bool bi : {false, true}) {
    SlabResult r;
    r.method = bi ? "surface bi" : "surface single";
    r.tets = rest;
    const Eigen::MatrixX3d d = surfaceDisplacement(Lsurf, bi, surfaceConstrained, surfaceDc);
    for (std::size_t i = 0; i < fromSurface.size(); ++i)
      r.tets.V.row(fromSurface[i]) += d.row(static_cast<Eigen::Index>(i));
    finish(r);
    out.push_back(r);
  }
  Eigen::MatrixX3d targets(constrained.size(), 3);
  for (std::size_t k = 0; k < constrained.size(); ++k)
    targets.row(static_cast<Eigen::Index>(k)) = rest.V.row(constrained[k]) + dc.row(static_cast<Eigen::Index>(k));
  for (LaplacianOrder order : {LaplacianOrder::Single, LaplacianOrder::Bi}) {
    SlabResult r;
    r.method = order == LaplacianOrder::Bi ? "volume bi" : "volume single";
    r.tets = rest;
    r.tets.V = VolumeLaplacianDeformation(rest, constrained, order).solve(targets);
    finish(r);
    out.push_back(r);
  }
  return out;
}

} // namespace tagmesh
