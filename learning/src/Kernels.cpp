// The bodies of the learner's hot kernels (Kernels.h), compiled into ompl_dqn_learning with the library's
// flags (builtIn()), and in the default build on x86-64 again into ompl_dqn_kernels_avx2 (-mavx2 -mfma) and
// ompl_dqn_kernels_avx512 (AVX-512 F/CD/BW/DQ/VL as well), OMPL_DQN_KERNELS_EXPORT naming each one's only
// exported symbol (see KernelsIsa.map.in). The expressions are those Mlp and Adam used inline before, so the
// built-in table computes what they computed.
#include "Kernels.h"

#include <cmath>

#include <Eigen/Core>

namespace ompl_dqn::learning::kernels {
namespace {

using Mat = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic>;
using ConstMap = Eigen::Map<const Mat, 0, Eigen::OuterStride<>>;
using ConstArray = Eigen::Map<const Eigen::ArrayXf>;
using Array = Eigen::Map<Eigen::ArrayXf>;

void gemm(bool transA, bool transB, long m, long n, long k, const float* a, long lda, const float* b,
          long ldb, float* c) {
  const ConstMap A(a, transA ? k : m, transA ? m : k, Eigen::OuterStride<>(lda));
  const ConstMap B(b, transB ? n : k, transB ? k : n, Eigen::OuterStride<>(ldb));
  Eigen::Map<Mat> C(c, m, n);
  if (!transA && !transB)
    C.noalias() = A * B;
  else if (!transA)
    C.noalias() = A * B.transpose();
  else if (!transB)
    C.noalias() = A.transpose() * B;
  else
    C.noalias() = A.transpose() * B.transpose();
}

void reluGrad(long n, const float* activation, const float* grad, float* out) {
  Array(out, n) = (ConstArray(activation, n) > 0.0f).select(ConstArray(grad, n), 0.0f);
}

// A plain loop, not an Eigen expression: Eigen vectorizes a float square root only with EIGEN_FAST_MATH (an
// approximate one), so the exact one the kernel libraries need ran a lane at a time. The compiler vectorizes
// this loop (Kernels.cpp is built with -fno-math-errno) with the exact square root of every lane, and its
// scalar tail rounds as its vector body does.
void adam(long n, float* p, float* m, float* v, const float* g, float b1, float b2, float lr, float eps) {
  const float a1 = 1.0f - b1, a2 = 1.0f - b2;
  for (long i = 0; i < n; ++i) {
    m[i] = b1 * m[i] + a1 * g[i];
    v[i] = b2 * v[i] + a2 * g[i] * g[i];
    p[i] -= lr * m[i] / (std::sqrt(v[i]) + eps);
  }
}

constexpr Table kTable{gemm, reluGrad, adam, OMPL_DQN_KERNELS_NAME};

}  // namespace

#ifndef OMPL_DQN_KERNELS_EXPORT
const Table& builtIn() { return kTable; }
#endif

}  // namespace ompl_dqn::learning::kernels

#ifdef OMPL_DQN_KERNELS_EXPORT
// The table's one exported symbol: ompl_dqn_kernels_avx2 or ompl_dqn_kernels_avx512 (learning/CMakeLists.txt).
extern "C" __attribute__((visibility("default"))) const ompl_dqn::learning::kernels::Table*
OMPL_DQN_KERNELS_EXPORT() {
  return &ompl_dqn::learning::kernels::kTable;
}
#endif
