// The bodies of the learner's hot kernels (Kernels.h), compiled twice: into ompl_dqn_learning with the
// library's flags (builtIn()), and into ompl_dqn_kernels_avx2 with -mavx2 -mfma (OMPL_DQN_KERNELS_AVX2
// defined; its one exported symbol is the C function ompl_dqn_kernels_avx2, see KernelsAvx2.map). The
// expressions are those Mlp and Adam used inline before, so the built-in table computes what they computed.
#include "Kernels.h"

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

void adam(long n, float* p, float* m, float* v, const float* g, float b1, float b2, float lr, float eps) {
  Array M(m, n), V(v, n);
  const ConstArray G(g, n);
  M = b1 * M + (1.0f - b1) * G;
  V = b2 * V + (1.0f - b2) * G * G;
  Array(p, n) -= lr * M / (V.sqrt() + eps);
}

constexpr Table kTable{gemm, reluGrad, adam, OMPL_DQN_KERNELS_NAME};

}  // namespace

#ifndef OMPL_DQN_KERNELS_AVX2
const Table& builtIn() { return kTable; }
#endif

}  // namespace ompl_dqn::learning::kernels

#ifdef OMPL_DQN_KERNELS_AVX2
extern "C" __attribute__((visibility("default"))) const ompl_dqn::learning::kernels::Table*
ompl_dqn_kernels_avx2() {
  return &ompl_dqn::learning::kernels::kTable;
}
#endif
