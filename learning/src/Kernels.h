#pragma once
// The learner's hot kernels (the matrix products of Mlp's forward and backward pass, the ReLU's gradient and
// Adam's step) behind a plain function interface: raw pointers and sizes, no Eigen type, so that one table
// can come from a library compiled for another instruction set.
//
// Kernels.cpp holds their bodies (Eigen on maps of the pointers). The library compiles it with its own flags
// (the portable table, or -march=native with OMPL_DQN_NATIVE); a build for any x86-64 compiles it again into
// the shared libraries ompl_dqn_kernels_avx2 (-mavx2 -mfma) and ompl_dqn_kernels_avx512 (AVX-512 as well),
// every symbol but their table local to them (so that no AVX2 or AVX-512 instantiation of an Eigen or
// standard template can stand in for the library's own). KernelDispatch.cpp chooses the table once: the
// widest the CPU runs, or the one the environment variable OMPL_DQN_KERNELS names (portable, avx2, avx512).

#include <cstddef>
#include <vector>

namespace ompl_dqn::learning::kernels {

/// The kernels of one instruction set. Matrices are column-major floats.
struct Table {
  /// C (m x n, contiguous) = op(A) * op(B), op(A) m x k, op(B) k x n; op(X) is X or, when \p transX, its
  /// transpose; lda and ldb are the stored matrices' column strides.
  void (*gemm)(bool transA, bool transB, long m, long n, long k, const float* a, long lda, const float* b,
               long ldb, float* c);
  /// y (m floats) = A x, A m x k, column stride lda: the product of one observation, gemm's with n = 1 bit
  /// for bit (its columns summed as Eigen's matrix-vector product sums them), but with the columns of x's
  /// zero entries left out (a zero adds nothing to a sum): the window's free cells, the unvisited ones and
  /// the hidden units the ReLU cut.
  void (*gemvSparse)(long m, long k, const float* a, long lda, const float* x, float* y);
  /// out[i] = activation[i] > 0 ? grad[i] : 0 for i < n (the ReLU's transpose).
  void (*reluGrad)(long n, const float* activation, const float* grad, float* out);
  /// One Adam step on n parameters: m = b1 m + (1 - b1) g, v = b2 v + (1 - b2) g^2, p -= lr m / (sqrt(v) +
  /// eps).
  void (*adam)(long n, float* p, float* m, float* v, const float* g, float b1, float b2, float lr, float eps);
  /// What the table was compiled for: "portable", "native", "avx2" or "avx512".
  const char* name;
};

/// The table compiled with the library's flags.
const Table& builtIn();
/// The tables this build has and this CPU runs, widest first, the built-in one last.
std::vector<const Table*> available();
/// The table in use: chosen once, on the first call (see the file comment).
const Table& active();

}  // namespace ompl_dqn::learning::kernels
