// The learner's hot kernels (learning/src/Kernels.h): every table this build has and this CPU runs (AVX-512,
// AVX2 + FMA, the one built with the library's flags) computes the products, the
// ReLU's gradient and Adam's step of a plain double-precision loop, within float rounding.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "../../learning/src/Kernels.h"
#include "ompl_dqn/maps/Random.h"

namespace kernels = ompl_dqn::learning::kernels;

namespace {

std::vector<float> randomValues(std::size_t n, std::mt19937_64& rng) {
  std::vector<float> v(n);
  for (float& x : v) x = static_cast<float>(2.0 * ompl_dqn::maps::uniform01(rng) - 1.0);
  return v;
}

const std::vector<const kernels::Table*> kTables = kernels::available();

}  // namespace

TEST(Kernels, TheTableInUseIsTheWidestTheCpuRunsUnlessTheEnvironmentNamesAnother) {
  ASSERT_FALSE(kTables.empty());
  EXPECT_EQ(kTables.back(), &kernels::builtIn());
  // OMPL_DQN_KERNELS names the table; one this build and CPU do not run leaves the widest (with a warning).
  const char* wanted = std::getenv("OMPL_DQN_KERNELS");
  const kernels::Table* expected = kTables.front();
  for (const kernels::Table* t : kTables)
    if (wanted != nullptr && std::string(wanted) == t->name) expected = t;
  EXPECT_EQ(&kernels::active(), expected);
  for (const kernels::Table* t : kTables) {
    const std::string name = t->name;
#if defined(__x86_64__)
    if (name == "avx2" || name == "avx512") {
      EXPECT_TRUE(__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"));
    }
    if (name == "avx512") {
      EXPECT_TRUE(__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw"));
    }
#endif
    if (t != &kernels::builtIn()) {
      EXPECT_STREQ(kernels::builtIn().name, "portable") << name;
    }
  }
}

TEST(Kernels, ProductsInEveryTranspositionEqualADoubleLoop) {
  std::mt19937_64 rng(11);
  // Odd sizes (no multiple of any vector width), a column stride past the rows, a single column (the
  // planner's one observation).
  for (const auto& [m, n, k] : std::vector<std::array<long, 3>>{{37, 5, 29}, {128, 64, 173}, {9, 1, 130}})
    for (int t = 0; t < 4; ++t) {
      const bool ta = t & 1, tb = t & 2;
      const long aRows = ta ? k : m, aCols = ta ? m : k, bRows = tb ? n : k, bCols = tb ? k : n;
      const long lda = aRows + 3, ldb = bRows + 1;
      const std::vector<float> a = randomValues(static_cast<std::size_t>(lda * aCols), rng);
      const std::vector<float> b = randomValues(static_cast<std::size_t>(ldb * bCols), rng);
      for (const kernels::Table* table : kTables) {
        std::vector<float> c(static_cast<std::size_t>(m * n), 99.0f);
        table->gemm(ta, tb, m, n, k, a.data(), lda, b.data(), ldb, c.data());
        for (long i = 0; i < m; ++i)
          for (long j = 0; j < n; ++j) {
            double want = 0.0;
            for (long p = 0; p < k; ++p)
              want += static_cast<double>(ta ? a[p + i * lda] : a[i + p * lda]) *
                      static_cast<double>(tb ? b[j + p * ldb] : b[p + j * ldb]);
            ASSERT_NEAR(c[i + j * m], want, 1e-5 * k) << table->name << " m " << m << " n " << n << " k " << k
                                                      << " transposes " << t << " at " << i << "," << j;
          }
      }
    }
}

// The planner's product of one observation leaves out x's zero entries (the window's free cells, the
// hidden units the ReLU cut) and must still give the bits of gemm with one column, on every table, signed
// zeros included: the network's shapes (173 and 128 columns: chunks of 16; 8 rows), fewer than 128 columns
// (one chunk), one row (Eigen's dot product), products small enough for Eigen's coefficient-wise path, rows
// that end in each of AVX-512's packet halves and in scalars (m mod 4 = 1, 2, 3), a column stride past the
// rows and one of 8100 floats (chunks of 4), x with half its entries +0 or -0, all of them, none.
TEST(Kernels, TheSparseProductOfOneColumnIsGemmsBitForBit) {
  std::mt19937_64 rng(15);
  for (const auto& [m, k, lda] : std::vector<std::array<long, 3>>{
           {128, 173, 128}, {128, 128, 128}, {8, 128, 8},   {9, 130, 12},      {37, 29, 40},
           {3, 200, 3},     {1, 173, 1},     {1, 128, 1},   {1, 256, 4},       {1, 12, 1},
           {4, 12, 4},      {8, 4, 8},       {10, 5, 13},   {6, 10, 6},        {2, 173, 2},
           {14, 29, 14},    {28, 173, 28},   {44, 300, 44}, {4095, 173, 4095}, {13, 300, 8100}}) {
    const std::vector<float> a = randomValues(static_cast<std::size_t>(lda * k), rng);
    for (int zeros = 0; zeros < 3; ++zeros) {
      std::vector<float> x = randomValues(static_cast<std::size_t>(k), rng);
      for (long j = 0; j < k; ++j)
        if (zeros == 2 || (zeros == 1 && (ompl_dqn::maps::uniform01(rng) < 0.5 || (j >= 16 && j < 32))))
          x[j] = ompl_dqn::maps::uniform01(rng) < 0.5 ? 0.0f : -0.0f;
      for (const kernels::Table* table : kTables) {
        std::vector<float> dense(static_cast<std::size_t>(m), 99.0f),
            sparse(static_cast<std::size_t>(m), 99.0f);
        table->gemm(false, false, m, 1, k, a.data(), lda, x.data(), k, dense.data());
        table->gemvSparse(m, k, a.data(), lda, x.data(), sparse.data());
        for (long i = 0; i < m; ++i)
          ASSERT_EQ(std::memcmp(&sparse[i], &dense[i], sizeof(float)), 0)
              << table->name << " " << m << "x" << k << " stride " << lda << " zeros " << zeros << " row "
              << i << ": " << sparse[i] << " vs " << dense[i];
      }
    }
  }
}

TEST(Kernels, ReluGradientPassesExactlyWhereTheActivationIsPositive) {
  std::mt19937_64 rng(12);
  const long n = 203;
  std::vector<float> act = randomValues(n, rng), grad = randomValues(n, rng);
  act[0] = 0.0f;  // the ReLU's output at its kink: no gradient
  for (const kernels::Table* table : kTables) {
    std::vector<float> out(n, 99.0f);
    table->reluGrad(n, act.data(), grad.data(), out.data());
    for (long i = 0; i < n; ++i) ASSERT_EQ(out[i], act[i] > 0.0f ? grad[i] : 0.0f) << table->name << " " << i;
  }
}

TEST(Kernels, AdamStepEqualsItsFormulaInDouble) {
  std::mt19937_64 rng(13);
  const long n = 1031;
  const std::vector<float> p0 = randomValues(n, rng), m0 = randomValues(n, rng), g = randomValues(n, rng);
  std::vector<float> v0 = randomValues(n, rng);
  for (float& x : v0) x = x * x;
  const float b1 = 0.9f, b2 = 0.999f, lr = 1e-3f, eps = 1e-8f;
  for (const kernels::Table* table : kTables) {
    std::vector<float> p = p0, m = m0, v = v0;
    table->adam(n, p.data(), m.data(), v.data(), g.data(), b1, b2, lr, eps);
    for (long i = 0; i < n; ++i) {
      const double mi = b1 * static_cast<double>(m0[i]) + (1.0 - b1) * g[i];
      const double vi = b2 * static_cast<double>(v0[i]) + (1.0 - b2) * static_cast<double>(g[i]) * g[i];
      ASSERT_NEAR(m[i], mi, 1e-6) << table->name << " " << i;
      ASSERT_NEAR(v[i], vi, 1e-6) << table->name << " " << i;
      const double step = lr * mi / (std::sqrt(vi) + eps);
      ASSERT_NEAR(p[i], p0[i] - step, 1e-6 + 1e-5 * std::abs(step)) << table->name << " " << i;
    }
  }
}

// Eigen does an unaligned array's first elements one by one and the rest in vectors: both must round alike,
// or the same seed would train another model wherever the heap put a matrix. The data at every offset of 0..7
// floats gives the same bits.
TEST(Kernels, ResultsDoNotDependOnTheDatasAlignment) {
  std::mt19937_64 rng(14);
  for (const auto& [m, n, k] : std::vector<std::array<long, 3>>{{9, 1, 8}, {3, 2, 5}, {37, 5, 29}}) {
    const std::vector<float> a = randomValues(static_cast<std::size_t>(m * k), rng);
    const std::vector<float> b = randomValues(static_cast<std::size_t>(k * n), rng);
    const std::vector<float> p0 = randomValues(static_cast<std::size_t>(m * k), rng);
    for (const kernels::Table* table : kTables) {
      std::vector<float> firstC, firstP;
      for (long off = 0; off < 8; ++off) {
        std::vector<float> as(off, 0.0f), bs(off, 0.0f), cs(static_cast<std::size_t>(off + m * n));
        as.insert(as.end(), a.begin(), a.end());
        bs.insert(bs.end(), b.begin(), b.end());
        table->gemm(false, false, m, n, k, as.data() + off, m, bs.data() + off, k, cs.data() + off);
        std::vector<float> ps = as, ms = bs, vs = as;
        ps.insert(ps.begin() + off, p0.begin(), p0.end());
        ms = ps;
        vs = ps;
        for (float& v : vs) v = v * v;
        table->adam(m * k, ps.data() + off, ms.data() + off, vs.data() + off, as.data() + off, 0.9f, 0.999f,
                    1e-3f, 1e-8f);
        const std::vector<float> c(cs.begin() + off, cs.end());
        const std::vector<float> p(ps.begin() + off, ps.begin() + off + m * k);
        if (off == 0) {
          firstC = c;
          firstP = p;
        }
        EXPECT_EQ(c, firstC) << table->name << " product " << m << "x" << n << "x" << k << " at offset "
                             << off;
        EXPECT_EQ(p, firstP) << table->name << " adam at offset " << off;
      }
    }
  }
}
