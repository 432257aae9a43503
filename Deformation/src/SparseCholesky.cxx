#include "tagmesh/deformation/SparseCholesky.h"

#include "tagmesh/segmentation/Error.h"

#ifdef TAGMESH_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>

namespace tagmesh {
namespace {
constexpr Eigen::Index kSupernodalFrom = 100000;
}

struct SparseCholesky::Impl {
#ifdef TAGMESH_HAVE_CHOLMOD
  std::unique_ptr<Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower>> cholmod;
#endif
  // Simplicial LLT of P A P^T (natural ordering: P is given, or AMD computed here).
  std::unique_ptr<Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>>> eigen;
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> P;
};

SparseCholesky::SparseCholesky() : impl_(std::make_unique<Impl>()) {}
SparseCholesky::~SparseCholesky() = default;
SparseCholesky::SparseCholesky(SparseCholesky&&) noexcept = default;
SparseCholesky& SparseCholesky::operator=(SparseCholesky&&) noexcept = default;

void SparseCholesky::factor(const Eigen::SparseMatrix<double>& A, const std::string& what,
                            const Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>* ordering)
{
  const std::string failure = what + ": the linear system is singular or not positive definite (too few or "
                                     "degenerate constraints, or NaN in the mesh)";
  impl_->cholmod.reset();
  impl_->eigen.reset();
#ifdef TAGMESH_HAVE_CHOLMOD
  if (A.rows() >= kSupernodalFrom) {
    impl_->cholmod = std::make_unique<Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower>>();
    impl_->cholmod->compute(A);
    if (impl_->cholmod->info() != Eigen::Success)
      throw Error(failure);
    return;
  }
#endif
  if (ordering) {
    impl_->P = *ordering;
  } else {
    Eigen::AMDOrdering<int> amd;
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> inverse;
    amd(A.selfadjointView<Eigen::Lower>(), inverse); // Eigen's orderings return P^-1
    impl_->P = inverse.inverse();
  }
  Eigen::SparseMatrix<double> PA;
  PA = A.selfadjointView<Eigen::Lower>().twistedBy(impl_->P);
  impl_->eigen = std::make_unique<
      Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>>>();
  impl_->eigen->compute(PA);
  if (impl_->eigen->info() != Eigen::Success)
    throw Error(failure);
}

Eigen::MatrixXd SparseCholesky::solve(const Eigen::MatrixXd& B) const
{
  Eigen::MatrixXd X;
#ifdef TAGMESH_HAVE_CHOLMOD
  if (impl_->cholmod)
    X = impl_->cholmod->solve(B);
#endif
  if (impl_->eigen)
    X = impl_->P.transpose() * impl_->eigen->solve(impl_->P * B);
  if (X.rows() == 0)
    throw std::logic_error("SparseCholesky::solve before factor");
  if (!X.allFinite())
    throw Error("sparse solve produced non-finite values (degenerate system)");
  return X;
}

const char* SparseCholesky::backend()
{
#ifdef TAGMESH_HAVE_CHOLMOD
  return "Eigen simplicial LLT below 100k unknowns, CHOLMOD supernodal LLT above";
#else
  return "Eigen simplicial LLT";
#endif
}

} // namespace tagmesh
