// Valence-3 removal (ValenceThreeRemoval.h): a spike raised on one triangle of a sphere
// (the triangle split at a lifted centre point) is taken out, giving the sphere back; a
// tetrahedron, whose every vertex has valence 3, is kept whole.
#include "tagmesh/deformation/SurfaceValidation.h"
#include "tagmesh/deformation/ValenceThreeRemoval.h"
#include "tagmesh/test/Shapes.h"

#include <gtest/gtest.h>

using namespace tagmesh;

TEST(ValenceThreeRemoval, TakesASpikeOutOfASphere)
{
  const TriangleMesh sphere = test::icosphere(3, 10.0); // every vertex of valence 5 or 6
  ASSERT_EQ(removeValenceThreeVertices(sphere).removed, 0);
  // Split face 7 at its centre, lifted 3 mm outwards: a valence-3 spike.
  TriangleMesh spiked = sphere;
  const Eigen::RowVector3i f = sphere.F.row(7);
  const Eigen::RowVector3d c = (sphere.V.row(f(0)) + sphere.V.row(f(1)) + sphere.V.row(f(2))) / 3.0;
  const int s = static_cast<int>(sphere.V.rows());
  spiked.V.conservativeResize(s + 1, 3);
  spiked.V.row(s) = c.normalized() * (c.norm() + 3.0);
  spiked.F.conservativeResize(sphere.F.rows() + 2, 3);
  spiked.F.row(7) << f(0), f(1), s;
  spiked.F.row(sphere.F.rows()) << f(1), f(2), s;
  spiked.F.row(sphere.F.rows() + 1) << f(2), f(0), s;
  ASSERT_EQ(closedSurfaceProblem(spiked), "");
  const ValenceThreeRemoval r = removeValenceThreeVertices(spiked);
  EXPECT_EQ(r.removed, 1);
  EXPECT_EQ(closedSurfaceProblem(r.mesh), "");
  ASSERT_EQ(r.mesh.V.rows(), sphere.V.rows());
  ASSERT_EQ(r.mesh.F.rows(), sphere.F.rows());
  EXPECT_TRUE(r.mesh.V.isApprox(sphere.V)); // the other vertices keep their order
  // The spike's triangle is the original one, in the sphere's orientation.
  bool found = false;
  for (Eigen::Index k = 0; k < r.mesh.F.rows(); ++k) {
    const Eigen::RowVector3i g = r.mesh.F.row(k);
    for (int rot = 0; rot < 3; ++rot)
      found = found || (g(rot) == f(0) && g((rot + 1) % 3) == f(1) && g((rot + 2) % 3) == f(2));
  }
  EXPECT_TRUE(found);
}

TEST(ValenceThreeRemoval, KeepsATetrahedron)
{
  TriangleMesh t;
  t.V.resize(4, 3);
  t.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  t.F.resize(4, 3);
  t.F << 0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2;
  const ValenceThreeRemoval r = removeValenceThreeVertices(t);
  EXPECT_EQ(r.removed, 0);
  EXPECT_EQ(r.mesh.F.rows(), 4);
  EXPECT_TRUE(r.mesh.V.isApprox(t.V));
}
