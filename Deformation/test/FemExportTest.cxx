// Tetrahedra of ExampleData's generic model (a closed myocardial surface, base plane z = 0,
// axis z): volume, quality, the three surfaces, embedding, and .vtu / .feb read back.
#include "tagmesh/deformation/FemExport.h"
#include "tagmesh/deformation/MeshIO.h"
#include "tagmesh/deformation/MeshMeasures.h"
#include "tagmesh/deformation/TetEmbedding.h"
#include "tagmesh/deformation/TetMeshing.h"
#include "tagmesh/test/TestSupport.h"

#include <Eigen/Geometry>
#include <expat.h>
#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <fstream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;
using namespace tagmesh;

namespace {

const TetMesh& exampleTets()
{
  static const TetMesh tets = tetrahedralize(readTriangleMesh(fs::path(TAGMESH_SOURCE_DIR) / "ExampleData/lv_model.vtp"));
  return tets;
}

// What an FEBio reader sees in a .feb file: node coordinates, element node lists, and the
// facets of each named surface (1-based ids as written).
struct FebContent {
  std::vector<Eigen::Vector3d> nodes;
  std::vector<std::vector<int>> elements;
  std::map<std::string, std::vector<std::vector<int>>> surfaces;
  std::string element, surface, text, febioVersion;
};

void start(void* data, const XML_Char* name, const XML_Char** attributes)
{
  auto& c = *static_cast<FebContent*>(data);
  c.text.clear();
  const std::string n = name;
  for (int i = 0; attributes[i]; i += 2) {
    if (n == "febio_spec" && std::string(attributes[i]) == "version")
      c.febioVersion = attributes[i + 1];
    if (n == "Elements" && std::string(attributes[i]) == "type")
      c.element = attributes[i + 1];
    if (n == "Surface" && std::string(attributes[i]) == "name")
      c.surface = attributes[i + 1];
  }
}

void text(void* data, const XML_Char* s, int len) { static_cast<FebContent*>(data)->text.append(s, len); }

std::vector<double> numbers(const std::string& s)
{
  std::vector<double> v;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    v.push_back(std::stod(item));
  return v;
}

void end(void* data, const XML_Char* name)
{
  auto& c = *static_cast<FebContent*>(data);
  const std::string n = name;
  if (n == "node") {
    const auto v = numbers(c.text);
    c.nodes.emplace_back(v.at(0), v.at(1), v.at(2));
  } else if (n == "elem") {
    const auto v = numbers(c.text);
    c.elements.emplace_back(v.begin(), v.end());
  } else if (n == "tri3") {
    const auto v = numbers(c.text);
    c.surfaces[c.surface].emplace_back(v.begin(), v.end());
  }
}

FebContent parseFeb(const fs::path& p)
{
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  const std::string xml = s.str();
  FebContent c;
  XML_Parser parser = XML_ParserCreate(nullptr);
  XML_SetUserData(parser, &c);
  XML_SetElementHandler(parser, start, end);
  XML_SetCharacterDataHandler(parser, text);
  const bool ok = XML_Parse(parser, xml.data(), static_cast<int>(xml.size()), 1) == XML_STATUS_OK;
  XML_ParserFree(parser);
  EXPECT_TRUE(ok) << p << " is not well-formed XML";
  return c;
}

} // namespace

TEST(TetMeshing, GenericModelGivesValidWellShapedTetrahedra)
{
  const TriangleMesh surface = readTriangleMesh(fs::path(TAGMESH_SOURCE_DIR) / "ExampleData/lv_model.vtp");
  const TetMesh& tets = exampleTets();
  const TetQuality q = tetQuality(tets);
  EXPECT_EQ(q.inverted, 0);
  EXPECT_NEAR(q.volume, enclosedVolume(surface), 0.01 * enclosedVolume(surface));
  EXPECT_GE(q.minDihedralDeg, 5.0);
  EXPECT_LE(q.maxRadiusEdgeRatio, 3.5);
  TriangleMesh boundary{tets.V, boundaryFaces(tets)};
  EXPECT_TRUE(meshTopology(boundary).closedManifold());
  EXPECT_NEAR(enclosedVolume(boundary), q.volume, 1e-6 * q.volume); // outward boundary, same volume
  EXPECT_THROW(tetrahedralize(TriangleMesh{surface.V, surface.F.topRows(100)}), Error); // not closed
}

TEST(TetMeshing, SurfacesAreTheBaseTheEndocardiumAndTheEpicardium)
{
  const TetMesh& tets = exampleTets();
  const auto s = lvSurfaces(tets, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero(), 94.0);
  ASSERT_EQ(s.size(), 3u);
  auto area = [&](const Eigen::MatrixX3i& F) {
    double a = 0;
    for (Eigen::Index f = 0; f < F.rows(); ++f)
      a += 0.5 * (tets.V.row(F(f, 1)) - tets.V.row(F(f, 0))).cross(tets.V.row(F(f, 2)) - tets.V.row(F(f, 0))).norm();
    return a;
  };
  for (Eigen::Index f = 0; f < s.at("base").rows(); ++f)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(tets.V(s.at("base")(f, k), 2), 0.0, 1.5); // the base plane (and its rim facets)
  EXPECT_LT(area(s.at("endo")), area(s.at("epi")));
  EXPECT_EQ(s.at("base").rows() + s.at("endo").rows() + s.at("epi").rows(), boundaryFaces(tets).rows());
}

TEST(TetMeshing, EmbeddingReproducesPointsAndFlagsOutsiders)
{
  const TetMesh& tets = exampleTets();
  Eigen::MatrixX3d P(3, 3);
  for (int k = 0; k < 2; ++k) { // two tet centroids
    const int t = k * 1000;
    P.row(k) = 0.25 * (tets.V.row(tets.T(t, 0)) + tets.V.row(tets.T(t, 1)) + tets.V.row(tets.T(t, 2)) + tets.V.row(tets.T(t, 3)));
  }
  P.row(2) << 0, 0, 50; // above the base
  const auto e = embedInTets(tets, P);
  for (int k = 0; k < 2; ++k) {
    ASSERT_GE(e[k].tet, 0);
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    for (int j = 0; j < 4; ++j)
      x += e[k].bary[j] * tets.V.row(tets.T(e[k].tet, j)).transpose();
    EXPECT_LE((x - P.row(k).transpose()).norm(), 1e-9);
  }
  EXPECT_EQ(e[2].tet, -1);
  EXPECT_GT(e[2].outside, 40.0);
}

TEST(FemExport, VtuAndFebReadBackTheSameMesh)
{
  const TetMesh& tets = exampleTets();
  const auto surfaces = lvSurfaces(tets, Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero(), 94.0);
  const fs::path dir = test::tempDir("fem-export");
  fs::create_directories(dir);
  writeTetMeshVtu(tets, dir / "m.vtu");
  writeFebio(tets, surfaces, dir / "m.feb");

  vtkNew<vtkXMLUnstructuredGridReader> r;
  r->SetFileName((dir / "m.vtu").c_str());
  r->Update();
  vtkUnstructuredGrid* g = r->GetOutput();
  ASSERT_EQ(g->GetNumberOfPoints(), tets.V.rows());
  ASSERT_EQ(g->GetNumberOfCells(), tets.T.rows());
  for (vtkIdType i : {vtkIdType(0), vtkIdType(tets.V.rows() / 2)})
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(g->GetPoint(i)[k], tets.V(i, k));
  for (vtkIdType t : {vtkIdType(0), vtkIdType(tets.T.rows() - 1)}) {
    EXPECT_EQ(g->GetCellType(t), VTK_TETRA);
    for (int k = 0; k < 4; ++k)
      EXPECT_EQ(g->GetCell(t)->GetPointId(k), tets.T(t, k));
  }

  const FebContent feb = parseFeb(dir / "m.feb");
  EXPECT_EQ(feb.febioVersion, "3.0");
  EXPECT_EQ(feb.element, "tet4");
  ASSERT_EQ(feb.nodes.size(), static_cast<std::size_t>(tets.V.rows()));
  ASSERT_EQ(feb.elements.size(), static_cast<std::size_t>(tets.T.rows()));
  for (std::size_t i = 0; i < feb.nodes.size(); ++i)
    EXPECT_LE((feb.nodes[i] - tets.V.row(static_cast<Eigen::Index>(i)).transpose()).cwiseAbs().maxCoeff(), 5e-7);
  for (std::size_t t = 0; t < feb.elements.size(); ++t)
    for (int k = 0; k < 4; ++k)
      ASSERT_EQ(feb.elements[t][k], tets.T(static_cast<Eigen::Index>(t), k) + 1);
  ASSERT_EQ(feb.surfaces.size(), 3u);
  for (const auto& [name, F] : surfaces) {
    ASSERT_EQ(feb.surfaces.at(name).size(), static_cast<std::size_t>(F.rows())) << name;
    for (Eigen::Index f = 0; f < F.rows(); ++f)
      for (int k = 0; k < 3; ++k)
        ASSERT_EQ(feb.surfaces.at(name)[f][k], F(f, k) + 1);
  }
}
