#pragma once
// Sparse symmetric positive-definite solver, factored once and reused for many right-hand
// sides. Large systems (100k unknowns and more): SuiteSparse CHOLMOD, supernodal, when
// TagMesh is built with it. Smaller ones: Eigen's simplicial LLT with a fill-reducing
// ordering computed once per mesh, faster there than CHOLMOD's own analysis plus
// factorisation (measured: docs/deformation.md). Without CHOLMOD, Eigen for all sizes.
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
  /// system left without enough constraints, or NaN entries), naming `what`. `ordering`, when
  /// given, is a fill-reducing permutation of A's pattern computed once and reused.
  void factor(const Eigen::SparseMatrix<double>& A, const std::string& what,
              const Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>* ordering = nullptr);
  /// Solves A X = B for every column of B.
  Eigen::MatrixXd solve(const Eigen::MatrixXd& B) const;

  static const char* backend();

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace tagmesh
