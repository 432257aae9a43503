#pragma once
// Sparse symmetric positive-definite solver, factored once and reused for many right-hand
// sides: SuiteSparse CHOLMOD (supernodal) when TagMesh is built with it, Eigen's
// SimplicialLDLT otherwise.
#include <Eigen/Sparse>

#include <memory>
#include <string>

namespace tagmesh {

class SparseCholesky {
public:
  SparseCholesky();
  ~SparseCholesky();
  SparseCholesky(SparseCholesky&&) noexcept;
  SparseCholesky& operator=(SparseCholesky&&) noexcept;

  /// Factors A (lower triangle used). Throws Error when A is not positive definite (e.g. a
  /// system left without enough constraints, or NaN entries), naming `what`.
  void factor(const Eigen::SparseMatrix<double>& A, const std::string& what);
  /// Solves A X = B for every column of B.
  Eigen::MatrixXd solve(const Eigen::MatrixXd& B) const;

  static const char* backend();

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace tagmesh
