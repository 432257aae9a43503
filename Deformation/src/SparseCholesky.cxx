#include "tagmesh/deformation/SparseCholesky.h"

#include "tagmesh/segmentation/Error.h"

#ifdef TAGMESH_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#else
#include <Eigen/SparseCholesky>
#endif

namespace tagmesh {
namespace {
constexpr Eigen::Index kSupernodalFrom = 100000;
}

struct SparseCholesky::Impl {
#ifdef TAGMESH_HAVE_CHOLMOD
  Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower> solver;
#else
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> solver;
#endif
};

SparseCholesky::SparseCholesky() : impl_(std::make_unique<Impl>()) {}
SparseCholesky::~SparseCholesky() = default;
SparseCholesky::SparseCholesky(SparseCholesky&&) noexcept = default;
SparseCholesky& SparseCholesky::operator=(SparseCholesky&&) noexcept = default;

void SparseCholesky::factor(const Eigen::SparseMatrix<double>& A, const std::string& what)
{
#ifdef TAGMESH_HAVE_CHOLMOD
  // Supernodal pays off on large systems (BLAS on dense supernodes); below ~100k unknowns
  // the simplicial factorisation is faster (measured: docs/deformation.md).
  impl_->solver.setMode(A.rows() < kSupernodalFrom ? Eigen::CholmodSimplicialLLt : Eigen::CholmodSupernodalLLt);
#endif
  impl_->solver.compute(A);
  if (impl_->solver.info() != Eigen::Success)
    throw Error(what + ": the linear system is singular or not positive definite (too few or degenerate "
                       "constraints, or NaN in the mesh)");
}

Eigen::MatrixXd SparseCholesky::solve(const Eigen::MatrixXd& B) const
{
  Eigen::MatrixXd X = impl_->solver.solve(B);
  if (!X.allFinite())
    throw Error("sparse solve produced non-finite values (degenerate system)");
  return X;
}

const char* SparseCholesky::backend()
{
#ifdef TAGMESH_HAVE_CHOLMOD
  return "CHOLMOD (simplicial LLT below 100k unknowns, supernodal above)";
#else
  return "Eigen SimplicialLDLT";
#endif
}

} // namespace tagmesh
