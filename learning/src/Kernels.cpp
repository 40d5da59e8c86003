// The bodies of the learner's hot kernels (Kernels.h), compiled into ompl_dqn_learning with the library's
// flags (builtIn()), and in the default build on x86-64 again into ompl_dqn_kernels_avx2 (-mavx2 -mfma) and
// ompl_dqn_kernels_avx512 (AVX-512 F/CD/BW/DQ/VL as well), OMPL_DQN_KERNELS_EXPORT naming each one's only
// exported symbol (see KernelsIsa.map.in). The expressions are those Mlp and Adam used inline before, so the
// built-in table computes what they computed.
#include "Kernels.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#if defined(__AVX2__)
#include <immintrin.h>
#endif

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

// gemvSparse's sums of rows [i, i + kCount packets P) over the columns nz[0, n) (x's non-zero entries in one
// chunk), each from 0 in column order with Eigen's multiply-add of P (fused where the table is compiled with
// FMA), then added to y: Eigen's matrix-vector product's operations on each row, with the accumulators in
// registers.
template <typename P, int kCount>
void addPackets(long i, const int* nz, int n, const float* a, long lda, const float* x, float* y) {
  namespace ei = Eigen::internal;
  constexpr long kLanes = sizeof(P) / sizeof(float);
  P acc[kCount];
  for (P& c : acc) c = ei::pset1<P>(0.0f);
  for (int t = 0; t < n; ++t) {
    const P xj = ei::pset1<P>(x[nz[t]]);
    const float* col = a + static_cast<long>(nz[t]) * lda + i;
    for (int c = 0; c < kCount; ++c) acc[c] = ei::pmadd(ei::ploadu<P>(col + c * kLanes), xj, acc[c]);
  }
  for (int c = 0; c < kCount; ++c)
    ei::pstoreu(y + i + c * kLanes, ei::padd(ei::ploadu<P>(y + i + c * kLanes), acc[c]));
}

// The columns j in [j0, j1) where x[j] != 0 (-0 is 0, a NaN is not), in increasing order, into nz; their
// count. The AVX-512 path stores a whole vector of 16 indices at nz + n, which ends before nz + (j1 - j0)
// since n <= j - j0 and j + 16 <= j1: nz needs room for j1 - j0 entries, as the scalar loop does.
int nonzeroColumns(const float* x, long j0, long j1, int* nz) {
  int n = 0;
  long j = j0;
#if defined(__AVX512F__)
  // A compare into a mask, the indices compressed in a register and stored whole (a compressing store to
  // memory is microcoded on some cores).
  __m512i index = _mm512_add_epi32(_mm512_set1_epi32(static_cast<int>(j0)),
                                   _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15));
  for (; j + 16 <= j1; j += 16) {
    const __mmask16 m = _mm512_cmp_ps_mask(_mm512_loadu_ps(x + j), _mm512_setzero_ps(), _CMP_NEQ_UQ);
    _mm512_storeu_si512(nz + n, _mm512_maskz_compress_epi32(m, index));
    n += __builtin_popcount(m);
    index = _mm512_add_epi32(index, _mm512_set1_epi32(16));
  }
#elif defined(__AVX2__)
  for (; j + 8 <= j1; j += 8)
    for (unsigned m = static_cast<unsigned>(
             _mm256_movemask_ps(_mm256_cmp_ps(_mm256_loadu_ps(x + j), _mm256_setzero_ps(), _CMP_NEQ_UQ)));
         m; m &= m - 1)
      nz[n++] = static_cast<int>(j) + __builtin_ctz(m);
#endif
  for (; j < j1; ++j) {
    nz[n] = static_cast<int>(j);
    n += x[j] != 0.0f;
  }
  return n;
}

// Eigen 3.4's column-major matrix-vector product (GeneralMatrixVector.h) sums chunks of columns (all of them
// below 128, else 16, or 4 for a column stride of 32000 bytes or more), each chunk from 0 in column order,
// and adds each chunk's sums to y in turn; on x86 every row but the last (rows mod 4) in packets (SSE's 4
// lanes, AVX's 8 then a half of 4, AVX-512's 16 then halves of 8 and 4: a fused multiply-add with FMA), those
// in scalars. The same sums here, less the columns where x is 0: a skipped term
// is an exact zero (fma(a, 0, c) = c, the weights are finite).
void gemvSparse(long m, long k, const float* a, long lda, const float* x, float* y) {
#if !defined(__x86_64__) && !defined(__i386__)
  // Elsewhere Eigen's packets and their halves differ (NEON's half is 2 lanes, fused): the dense product.
  return gemm(false, false, m, 1, k, a, lda, x, k, y);
#else
  // Eigen's products too small for its kernels go coefficient by coefficient, and a single row is its dot
  // product: one sum from the first term, a product then a sum each (no vector path: the row is strided).
  if (m + k + 1 < EIGEN_GEMM_TO_COEFFBASED_THRESHOLD) return gemm(false, false, m, 1, k, a, lda, x, k, y);
  if (m == 1) {
    float c = 0.0f;
    for (long j = 0; j < k; ++j)
      if (x[j] != 0.0f) c += a[j * lda] * x[j];
    y[0] = c;
    return;
  }
  using Wide = Eigen::internal::packet_traits<float>::type;          // the table's widest packet
  using Narrow = Eigen::internal::find_best_packet<float, 4>::type;  // 4 lanes (SSE), or float
  constexpr long kWide = sizeof(Wide) / sizeof(float), kNarrow = sizeof(Narrow) / sizeof(float);
  const long chunk = k < 128 ? k : (lda * static_cast<long>(sizeof(float)) < 32000 ? 16 : 4);
  const long packed = m - m % 4;  // rows done in packets
  for (long i = 0; i < m; ++i) y[i] = 0.0f;
  int nz[128];  // a chunk's columns: at most 127 (k < 128) or 16
  for (long j0 = 0; j0 < k; j0 += chunk) {
    const int n = nonzeroColumns(x, j0, std::min(j0 + chunk, k), nz);
    if (n == 0) continue;
    long i = 0;
    for (; i + 4 * kWide <= packed; i += 4 * kWide) addPackets<Wide, 4>(i, nz, n, a, lda, x, y);
    for (; i + kWide <= packed; i += kWide) addPackets<Wide, 1>(i, nz, n, a, lda, x, y);
    for (; i + kNarrow <= packed; i += kNarrow) addPackets<Narrow, 1>(i, nz, n, a, lda, x, y);
    for (; i < m; ++i) {  // Eigen's scalar rows: a product, then a sum
      float c = 0.0f;
      for (int t = 0; t < n; ++t) c += a[static_cast<long>(nz[t]) * lda + i] * x[nz[t]];
      y[i] += c;
    }
  }
#endif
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

constexpr Table kTable{gemm, gemvSparse, reluGrad, adam, OMPL_DQN_KERNELS_NAME};

}  // namespace

#ifndef OMPL_DQN_KERNELS_EXPORT
const Table& builtIn() { return kTable; }
#endif

}  // namespace ompl_dqn::learning::kernels

#ifdef OMPL_DQN_KERNELS_EXPORT
// The table's one exported symbol: ompl_dqn_kernels_avx2 or ompl_dqn_kernels_avx512
// (learning/CMakeLists.txt).
extern "C" __attribute__((visibility("default"))) const ompl_dqn::learning::kernels::Table*
OMPL_DQN_KERNELS_EXPORT() {
  return &ompl_dqn::learning::kernels::kTable;
}
#endif
