#pragma once
// An FEM-ready myocardium: the boundary of a tetrahedral LV mesh split into the endocardial,
// epicardial and basal surfaces, written as VTK .vtu and as an FEBio input file (.feb:
// nodes, tet4 elements, and the three surfaces as named facet sets).
#include "tagmesh/deformation/TetMesh.h"

#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>

#include <filesystem>
#include <map>
#include <string>

namespace tagmesh {

/// Boundary triangles of the tet mesh (faces of one tetrahedron only), oriented outwards.
Eigen::MatrixX3i boundaryFaces(const TetMesh& mesh);

/// The boundary split by region: "base" (faces within 30 degrees of facing along `axis`,
/// apex -> base, within 8 % of `length` of the base level through `basePoint`), and the two
/// surfaces the base separates: "epi" (the larger) and "endo"; islands under 2 % of the area
/// on the base rim join the base. Throws Error when removing the base does not leave two
/// surfaces.
std::map<std::string, Eigen::MatrixX3i> lvSurfaces(const TetMesh& mesh, const Eigen::Vector3d& axis,
                                                   const Eigen::Vector3d& basePoint, double length);

/// A vtkUnstructuredGrid of tetrahedra as a TetMesh (throws Error naming `what` when it is
/// empty, holds other cell types or has non-finite coordinates), and back.
TetMesh toTetMesh(vtkUnstructuredGrid* grid, const std::string& what);
vtkSmartPointer<vtkUnstructuredGrid> toUnstructuredGrid(const TetMesh& mesh);

/// Reads a VTK XML unstructured grid of tetrahedra. Throws Error naming the file when it is
/// missing, unreadable, empty, holds other cell types, or has non-finite coordinates.
TetMesh readTetMeshVtu(const std::filesystem::path& path);

/// VTK XML unstructured grid (tetrahedra), atomically.
void writeTetMeshVtu(const TetMesh& mesh, const std::filesystem::path& path);

/// FEBio 3.0 input file with the Mesh section: Nodes "myocardium" (1-based ids), Elements
/// type tet4 "myocardium", and one Surface (tri3 facets) per entry of `surfaces`. Material,
/// boundary conditions and loads are the user's to add.
void writeFebio(const TetMesh& mesh, const std::map<std::string, Eigen::MatrixX3i>& surfaces,
                const std::filesystem::path& path);

} // namespace tagmesh
