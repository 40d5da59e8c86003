#include "ompl_dqn/learning/QuantizedNetwork.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "ompl_dqn/learning/Mlp.h"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define OMPL_DQN_X86 1
#endif

namespace ompl_dqn::learning {

namespace {

constexpr int kRowsPerBlock = 8;  // rows of one 32-byte block
constexpr int kColsPerGroup = 4;  // columns of one block (one int32 lane)
constexpr int kBlockBytes = kRowsPerBlock * kColsPerGroup;
constexpr int kLastChunk = 16;  // rows of the fp32 last layer summed together

// The hot loops of one forward pass, one set per kernel. Both sets do the same IEEE operations in the same
// order (this file is compiled with -ffp-contract=off) and exact int32 sums, so their outputs are equal.
struct Kernels {
  // max |x[0, n)|.
  float (*maxAbs)(const float* x, int n);
  // q[j] = quantize(x[j], inverse), j < n.
  void (*quantize)(const float* x, int n, float inverse, std::int8_t* q);
  // acc[8 rb + r] = the int32 sum over the groups list[0, count) of the weights of row 8 rb + r times x (4
  // int8 per group), every row block rb; weight block (rb, g) starts at w + 32 (rb groups + g).
  void (*gemv)(const std::int8_t* w, int rowBlocks, int groups, const int* list, int count,
               const std::int8_t* x, bool signedInput, std::int32_t* acc);
  // y[i] (+)= scale * acc[i], i < n (= when first).
  void (*dequantize)(const std::int32_t* acc, float scale, int n, bool first, float* y);
  // y[i] = max(bias[i] + rowScale[i] * y[i], 0), i < n.
  void (*biasRelu)(const float* rowScale, const float* bias, int n, float* y);
  // out[i] = (even[i] + odd[i]) + b[i] over a chunk of 16 rows: even sums the even columns' products,
  // odd the odd ones'; w holds the chunk column by column.
  void (*lastChunk)(const float* w, int cols, const float* x, float* sums);
};

// The symmetric int8 code of v on the scale 127 / max (inverse): round half away from zero, clamped.
std::int8_t quantize(float v, float inverse) {
  const float t = v * inverse;
  const int q = static_cast<int>(t + (t >= 0.0f ? 0.5f : -0.5f));
  return static_cast<std::int8_t>(std::clamp(q, -127, 127));
}

float maxAbsPortable(const float* x, int n) {
  float top = 0.0f;
  for (int j = 0; j < n; ++j) top = std::max(top, std::abs(x[j]));
  return top;
}

void quantizePortable(const float* x, int n, float inverse, std::int8_t* q) {
  for (int j = 0; j < n; ++j) q[j] = quantize(x[j], inverse);
}

void gemvPortable(const std::int8_t* w, int rowBlocks, int groups, const int* list, int count,
                  const std::int8_t* x, bool, std::int32_t* acc) {
  for (int rb = 0; rb < rowBlocks; ++rb) {
    std::int32_t a[kRowsPerBlock] = {0};
    for (int i = 0; i < count; ++i) {
      const int g = list[i];
      const std::int8_t* block = w + (static_cast<std::size_t>(rb) * groups + g) * kBlockBytes;
      const std::int8_t* xg = x + kColsPerGroup * g;
      for (int r = 0; r < kRowsPerBlock; ++r)
        for (int c = 0; c < kColsPerGroup; ++c)
          a[r] += static_cast<std::int32_t>(block[kColsPerGroup * r + c]) * static_cast<std::int32_t>(xg[c]);
    }
    std::copy(a, a + kRowsPerBlock, acc + kRowsPerBlock * rb);
  }
}

void dequantizePortable(const std::int32_t* acc, float scale, int n, bool first, float* y) {
  for (int i = 0; i < n; ++i) y[i] = (first ? 0.0f : y[i]) + scale * static_cast<float>(acc[i]);
}

void biasReluPortable(const float* rowScale, const float* bias, int n, float* y) {
  for (int i = 0; i < n; ++i) {
    const float v = bias[i] + rowScale[i] * y[i];
    y[i] = v > 0.0f ? v : 0.0f;
  }
}

void lastChunkPortable(const float* w, int cols, const float* x, float* sums) {
  float even[kLastChunk] = {0}, odd[kLastChunk] = {0};
  int j = 0;
  for (; j + 2 <= cols; j += 2, w += 2 * kLastChunk)
    for (int i = 0; i < kLastChunk; ++i) {
      even[i] += w[i] * x[j];
      odd[i] += w[kLastChunk + i] * x[j + 1];
    }
  if (j < cols)
    for (int i = 0; i < kLastChunk; ++i) even[i] += w[i] * x[j];
  for (int i = 0; i < kLastChunk; ++i) sums[i] = even[i] + odd[i];
}

constexpr Kernels kPortable{maxAbsPortable,     quantizePortable, gemvPortable,
                            dequantizePortable, biasReluPortable, lastChunkPortable};

#ifdef OMPL_DQN_X86
#define OMPL_DQN_AVX2 __attribute__((target("avx2,fma")))

OMPL_DQN_AVX2 float maxAbsAvx2(const float* x, int n) {
  const __m256 magnitude = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff));
  __m256 top = _mm256_setzero_ps();
  int j = 0;
  for (; j + 8 <= n; j += 8) top = _mm256_max_ps(top, _mm256_and_ps(_mm256_loadu_ps(x + j), magnitude));
  float lanes[8];
  _mm256_storeu_ps(lanes, top);
  float m = 0.0f;
  for (float l : lanes) m = std::max(m, l);
  for (; j < n; ++j) m = std::max(m, std::abs(x[j]));
  return m;
}

OMPL_DQN_AVX2 void quantizeAvx2(const float* x, int n, float inverse, std::int8_t* q) {
  const __m256 inv = _mm256_set1_ps(inverse), half = _mm256_set1_ps(0.5f);
  const __m256 sign = _mm256_castsi256_ps(_mm256_set1_epi32(static_cast<int>(0x80000000u)));
  const __m256i hi = _mm256_set1_epi32(127), lo = _mm256_set1_epi32(-127);
  int j = 0;
  for (; j + 8 <= n; j += 8) {
    const __m256 t = _mm256_mul_ps(_mm256_loadu_ps(x + j), inv);
    // t + copysign(0.5, t), truncated: quantize()'s rounding (a -0 product rounds to 0 either way).
    const __m256 r = _mm256_add_ps(t, _mm256_or_ps(_mm256_and_ps(t, sign), half));
    const __m256i v = _mm256_max_epi32(lo, _mm256_min_epi32(hi, _mm256_cvttps_epi32(r)));
    const __m128i w16 = _mm_packs_epi32(_mm256_castsi256_si128(v), _mm256_extracti128_si256(v, 1));
    _mm_storel_epi64(reinterpret_cast<__m128i*>(q + j), _mm_packs_epi16(w16, w16));
  }
  for (; j < n; ++j) q[j] = quantize(x[j], inverse);
}

// One block's 32 products into the 8 row sums of \p a: vpmaddubsw takes unsigned times signed bytes, so a
// signed input enters as |x| with its sign moved onto the weights (vpsignb). No int16 saturation: |x|, |w| <=
// 127, so a pair sums to at most 2 * 127^2 = 32258.
template <bool Signed>
OMPL_DQN_AVX2 inline __m256i blockDot(__m256i a, const std::int8_t* block, __m256i xu, __m256i xs,
                                      __m256i ones) {
  __m256i wv = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(block));
  if (Signed) wv = _mm256_sign_epi8(wv, xs);
  return _mm256_add_epi32(a, _mm256_madd_epi16(_mm256_maddubs_epi16(xu, wv), ones));
}

template <bool Signed>
OMPL_DQN_AVX2 void gemvAvx2T(const std::int8_t* w, int rowBlocks, int groups, const int* list, int count,
                             const std::int8_t* x, std::int32_t* acc) {
  const __m256i ones = _mm256_set1_epi16(1);
  const std::size_t stride = static_cast<std::size_t>(groups) * kBlockBytes;
  int rb = 0;
  // Four row blocks at a time share each broadcast input group.
  for (; rb + 4 <= rowBlocks; rb += 4) {
    __m256i a0 = _mm256_setzero_si256(), a1 = a0, a2 = a0, a3 = a0;
    const std::int8_t* const rows = w + static_cast<std::size_t>(rb) * stride;
    for (int i = 0; i < count; ++i) {
      const int g = list[i];
      const std::int8_t* p = rows + static_cast<std::size_t>(g) * kBlockBytes;
      std::int32_t four;
      std::memcpy(&four, x + kColsPerGroup * g, sizeof four);
      const __m256i xs = _mm256_set1_epi32(four);
      const __m256i xu = Signed ? _mm256_abs_epi8(xs) : xs;
      a0 = blockDot<Signed>(a0, p, xu, xs, ones);
      a1 = blockDot<Signed>(a1, p + stride, xu, xs, ones);
      a2 = blockDot<Signed>(a2, p + 2 * stride, xu, xs, ones);
      a3 = blockDot<Signed>(a3, p + 3 * stride, xu, xs, ones);
    }
    __m256i* out = reinterpret_cast<__m256i*>(acc + kRowsPerBlock * rb);
    _mm256_storeu_si256(out, a0);
    _mm256_storeu_si256(out + 1, a1);
    _mm256_storeu_si256(out + 2, a2);
    _mm256_storeu_si256(out + 3, a3);
  }
  for (; rb < rowBlocks; ++rb) {
    __m256i a = _mm256_setzero_si256();
    const std::int8_t* const rows = w + static_cast<std::size_t>(rb) * stride;
    for (int i = 0; i < count; ++i) {
      const int g = list[i];
      std::int32_t four;
      std::memcpy(&four, x + kColsPerGroup * g, sizeof four);
      const __m256i xs = _mm256_set1_epi32(four);
      a = blockDot<Signed>(a, rows + static_cast<std::size_t>(g) * kBlockBytes,
                           Signed ? _mm256_abs_epi8(xs) : xs, xs, ones);
    }
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(acc + kRowsPerBlock * rb), a);
  }
}

void gemvAvx2(const std::int8_t* w, int rowBlocks, int groups, const int* list, int count,
              const std::int8_t* x, bool signedInput, std::int32_t* acc) {
  if (signedInput)
    gemvAvx2T<true>(w, rowBlocks, groups, list, count, x, acc);
  else
    gemvAvx2T<false>(w, rowBlocks, groups, list, count, x, acc);
}

OMPL_DQN_AVX2 void dequantizeAvx2(const std::int32_t* acc, float scale, int n, bool first, float* y) {
  const __m256 s = _mm256_set1_ps(scale);
  int i = 0;
  for (; i + 8 <= n; i += 8) {
    const __m256 base = first ? _mm256_setzero_ps() : _mm256_loadu_ps(y + i);
    const __m256 a = _mm256_cvtepi32_ps(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(acc + i)));
    _mm256_storeu_ps(y + i, _mm256_add_ps(base, _mm256_mul_ps(s, a)));
  }
  for (; i < n; ++i) y[i] = (first ? 0.0f : y[i]) + scale * static_cast<float>(acc[i]);
}

OMPL_DQN_AVX2 void biasReluAvx2(const float* rowScale, const float* bias, int n, float* y) {
  const __m256 zero = _mm256_setzero_ps();
  int i = 0;
  for (; i + 8 <= n; i += 8) {
    const __m256 v = _mm256_add_ps(_mm256_loadu_ps(bias + i),
                                   _mm256_mul_ps(_mm256_loadu_ps(rowScale + i), _mm256_loadu_ps(y + i)));
    _mm256_storeu_ps(y + i, _mm256_max_ps(v, zero));  // +0 for -0, as the portable kernel
  }
  for (; i < n; ++i) {
    const float v = bias[i] + rowScale[i] * y[i];
    y[i] = v > 0.0f ? v : 0.0f;
  }
}

OMPL_DQN_AVX2 void lastChunkAvx2(const float* w, int cols, const float* x, float* sums) {
  static_assert(kLastChunk == 16, "two registers a chunk");
  __m256 e0 = _mm256_setzero_ps(), e1 = e0, o0 = e0, o1 = e0;
  int j = 0;
  for (; j + 2 <= cols; j += 2, w += 2 * kLastChunk) {
    const __m256 v0 = _mm256_set1_ps(x[j]), v1 = _mm256_set1_ps(x[j + 1]);
    e0 = _mm256_add_ps(e0, _mm256_mul_ps(_mm256_loadu_ps(w), v0));
    e1 = _mm256_add_ps(e1, _mm256_mul_ps(_mm256_loadu_ps(w + 8), v0));
    o0 = _mm256_add_ps(o0, _mm256_mul_ps(_mm256_loadu_ps(w + 16), v1));
    o1 = _mm256_add_ps(o1, _mm256_mul_ps(_mm256_loadu_ps(w + 24), v1));
  }
  if (j < cols) {
    const __m256 v0 = _mm256_set1_ps(x[j]);
    e0 = _mm256_add_ps(e0, _mm256_mul_ps(_mm256_loadu_ps(w), v0));
    e1 = _mm256_add_ps(e1, _mm256_mul_ps(_mm256_loadu_ps(w + 8), v0));
  }
  _mm256_storeu_ps(sums, _mm256_add_ps(e0, o0));
  _mm256_storeu_ps(sums + 8, _mm256_add_ps(e1, o1));
}

constexpr Kernels kAvx2{maxAbsAvx2, quantizeAvx2, gemvAvx2, dequantizeAvx2, biasReluAvx2, lastChunkAvx2};
#undef OMPL_DQN_AVX2
#endif

const Kernels& kernelsOf(QuantizedNetwork::Kernel k) {
#ifdef OMPL_DQN_X86
  if (k == QuantizedNetwork::Kernel::Avx2) return kAvx2;
#endif
  (void)k;
  return kPortable;
}

int roundUp(int n, int m) { return (n + m - 1) / m * m; }

}  // namespace

bool QuantizedNetwork::kernelAvailable(Kernel kernel) {
  if (kernel == Kernel::Portable) return true;
#ifdef OMPL_DQN_X86
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;
#endif
}

QuantizedNetwork::Kernel QuantizedNetwork::bestKernel() {
  return kernelAvailable(Kernel::Avx2) ? Kernel::Avx2 : Kernel::Portable;
}

void QuantizedNetwork::setKernel(Kernel kernel) {
  if (!kernelAvailable(kernel)) throw std::invalid_argument("this CPU does not run the AVX2 kernel");
  kernel_ = kernel;
}

QuantizedNetwork::QuantizedNetwork(const Mlp& network)
    : inputSize_(network.inputSize()),
      outputSize_(network.outputSize()),
      inputSkip_(network.inputSkip()),
      dueling_(network.dueling()),
      kernel_(bestKernel()) {
  const auto& layers = network.layers();
  int widest = inputSize_;
  std::size_t maxSegments = 1, maxAcc = 0;
  for (std::size_t k = 0; k + 1 < layers.size(); ++k) {
    const auto& w = layers[k].w;
    Int8Layer l;
    l.rows = static_cast<int>(w.rows());
    l.cols = static_cast<int>(w.cols());
    l.rowBlocks = roundUp(l.rows, kRowsPerBlock) / kRowsPerBlock;
    // The first layer's input segments: around the residual input's values, which have a range of their own.
    std::vector<int> cuts{0};
    if (k == 0 && inputSkip_ >= 0) cuts.insert(cuts.end(), {inputSkip_, inputSkip_ + outputSize_});
    cuts.push_back(l.cols);
    int padded = 0;
    for (std::size_t s = 0; s + 1 < cuts.size(); ++s)
      if (cuts[s + 1] > cuts[s]) {
        l.segments.push_back({cuts[s], cuts[s + 1], padded});
        padded += roundUp(cuts[s + 1] - cuts[s], kColsPerGroup);
      }
    l.groups = padded / kColsPerGroup;
    const int paddedRows = l.rowBlocks * kRowsPerBlock;
    l.w.assign(static_cast<std::size_t>(paddedRows) * padded, 0);
    l.rowScale.assign(static_cast<std::size_t>(paddedRows), 0.0f);
    l.bias.assign(static_cast<std::size_t>(paddedRows), 0.0f);
    for (int i = 0; i < l.rows; ++i) {
      float top = 0.0f;
      for (int j = 0; j < l.cols; ++j) top = std::max(top, std::abs(w(i, j)));
      l.rowScale[i] = top / 127.0f;
      l.bias[i] = layers[k].b(i);
      if (top == 0.0f) continue;
      const double inverse = 127.0 / top;
      const int rb = i / kRowsPerBlock, r = i % kRowsPerBlock;
      for (const Int8Layer::Segment& s : l.segments)
        for (int j = s.from; j < s.to; ++j) {
          const int pc = s.paddedFrom + (j - s.from);
          const long q = std::lround(static_cast<double>(w(i, j)) * inverse);
          l.w[(static_cast<std::size_t>(rb) * l.groups + pc / kColsPerGroup) * kBlockBytes +
              kColsPerGroup * r + pc % kColsPerGroup] = static_cast<std::int8_t>(std::clamp(q, -127L, 127L));
        }
    }
    widest = std::max({widest, padded, paddedRows});
    maxSegments = std::max(maxSegments, l.segments.size());
    maxAcc = std::max(maxAcc, l.segments.size() * static_cast<std::size_t>(paddedRows));
    hidden_.push_back(std::move(l));
  }
  const auto& last = layers.back();
  lastRows_ = static_cast<int>(last.w.rows());
  lastCols_ = static_cast<int>(last.w.cols());
  // Chunks of kLastChunk rows (the last zero-padded), each stored a column at a time.
  lastW_.assign(static_cast<std::size_t>(roundUp(lastRows_, kLastChunk)) * lastCols_, 0.0f);
  for (int i = 0; i < lastRows_; ++i)
    for (int j = 0; j < lastCols_; ++j)
      lastW_[(static_cast<std::size_t>(i / kLastChunk) * lastCols_ + j) * kLastChunk + i % kLastChunk] =
          last.w(i, j);
  lastB_.assign(last.b.data(), last.b.data() + lastRows_);
  // The padding of every quantized input stays 0: only the segments' columns are ever written.
  xq_.assign(static_cast<std::size_t>(widest), 0);
  groupList_.assign(static_cast<std::size_t>(widest) / kColsPerGroup + 1, 0);
  xScale_.assign(maxSegments, 0.0f);
  acc_.assign(maxAcc, 0);
  h_.assign(static_cast<std::size_t>(widest), 0.0f);
  last_.assign(static_cast<std::size_t>(lastRows_), 0.0f);
}

std::size_t QuantizedNetwork::parameterBytes() const {
  std::size_t n = (lastW_.size() + lastB_.size()) * sizeof(float);
  for (const Int8Layer& l : hidden_) n += l.w.size() + (l.rowScale.size() + l.bias.size()) * sizeof(float);
  return n;
}

void QuantizedNetwork::predictSample(const float* x, float* out) const {
  const Kernels& kernels = kernelsOf(kernel_);
  const float* in = x;
  for (std::size_t k = 0; k < hidden_.size(); ++k) {
    const Int8Layer& l = hidden_[k];
    const int paddedRows = l.rowBlocks * kRowsPerBlock;
    for (std::size_t s = 0; s < l.segments.size(); ++s) {
      const Int8Layer::Segment& seg = l.segments[s];
      const int n = seg.to - seg.from;
      // The segment quantized on its own scale (0 when it is all 0; the layout's padding stays 0).
      const float top = kernels.maxAbs(in + seg.from, n);
      std::int8_t* q = xq_.data() + seg.paddedFrom;
      if (top == 0.0f)
        std::fill(q, q + n, std::int8_t{0});
      else
        kernels.quantize(in + seg.from, n, 127.0f / top, q);
      // The segment's groups of 4 inputs that are not all 0 (a zero adds nothing to an int32 sum: the
      // window's free and unvisited cells, the hidden units the ReLU cut), listed without a branch.
      const int g0 = seg.paddedFrom / kColsPerGroup;
      const int g1 = g0 + roundUp(n, kColsPerGroup) / kColsPerGroup;
      int* const list = groupList_.data();
      int count = 0;
      for (int g = g0; g < g1; ++g) {
        std::int32_t four;
        std::memcpy(&four, xq_.data() + kColsPerGroup * g, sizeof four);
        list[count] = g;
        count += four != 0;
      }
      // Only the network's input can be negative; hidden inputs are ReLU outputs.
      std::int32_t* acc = acc_.data() + s * static_cast<std::size_t>(paddedRows);
      kernels.gemv(l.w.data(), l.rowBlocks, l.groups, list, count, xq_.data(), k == 0, acc);
      xScale_[s] = top / 127.0f;
    }
    // Dequantized: the row's scale times the sum of the segments' scaled sums, then bias and ReLU (h_ is
    // written after this layer's input, which it may be, was quantized).
    for (std::size_t s = 0; s < l.segments.size(); ++s)
      kernels.dequantize(acc_.data() + s * static_cast<std::size_t>(paddedRows), xScale_[s], l.rows, s == 0,
                         h_.data());
    kernels.biasRelu(l.rowScale.data(), l.bias.data(), l.rows, h_.data());
    in = h_.data();
  }
  // The fp32 last layer in chunks of 16 rows.
  for (int i0 = 0; i0 < lastRows_; i0 += kLastChunk) {
    float sums[kLastChunk];
    kernels.lastChunk(lastW_.data() + static_cast<std::size_t>(i0) * lastCols_, lastCols_, in, sums);
    for (int i = 0; i < kLastChunk && i0 + i < lastRows_; ++i) last_[i0 + i] = sums[i] + lastB_[i0 + i];
  }
  if (dueling_) {
    // Mlp::aggregate: Q_a = A_a + (V - mean_b A_b), the advantages in rows 1..n.
    float sum = 0.0f;
    for (int a = 0; a < outputSize_; ++a) sum += last_[a + 1];
    const float shift = last_[0] - sum / static_cast<float>(outputSize_);
    for (int a = 0; a < outputSize_; ++a) out[a] = last_[a + 1] + shift;
  } else {
    for (int a = 0; a < outputSize_; ++a) out[a] = last_[a];
  }
  if (inputSkip_ >= 0)
    for (int a = 0; a < outputSize_; ++a) out[a] += x[inputSkip_ + a];
}

}  // namespace ompl_dqn::learning
