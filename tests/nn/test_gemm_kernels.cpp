// The matrix-product kernels of each ISA (nn/gemm_kernels.h) against a
// naive triple loop, on shapes that cross the blocking: the baseline always,
// AVX-512 where this CPU has it. And the dispatch: the kernels nn/gemm.h
// uses are the CPU's best unless STRIDER_GEMM_ISA=baseline.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "nn/gemm.h"

namespace strider::nn {
namespace {

template <typename T>
Matrix<T> random_matrix(long rows, long cols, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  Matrix<T> m(rows, cols);
  for (long i = 0; i < m.size(); ++i) m.data()[i] = T(u(rng));
  return m;
}

template <typename T>
void check_kernels(const GemmKernels<T>& k, double tolerance) {
  std::mt19937 rng(7);
  for (auto [n, kk, m] : {std::array<long, 3>{1, 1, 1}, {5, 7, 3}, {33, 64, 17}, {70, 129, 48}}) {
    const Matrix<T> a = random_matrix<T>(n, kk, rng), b = random_matrix<T>(m, kk, rng), b2 = random_matrix<T>(kk, m, rng);
    const Matrix<T> at = random_matrix<T>(kk, n, rng), b3 = random_matrix<T>(kk, m, rng);
    Matrix<T> nt(n, m), nn(n, m), tn = random_matrix<T>(n, m, rng);
    const Matrix<T> tn0 = tn;
    k.nt(a.data(), kk, b.data(), kk, nt.data(), m, n, kk, m, T(1));
    k.nn(a.data(), kk, b2.data(), m, nn.data(), m, n, kk, m, T(0.5));
    k.tn_add(at.data(), n, b3.data(), m, tn.data(), m, n, kk, m, T(-2));
    for (long i = 0; i < n; ++i)
      for (long j = 0; j < m; ++j) {
        double want_nt = 0, want_nn = 0, want_tn = double(tn0(i, j));
        for (long p = 0; p < kk; ++p) {
          want_nt += double(a(i, p)) * double(b(j, p));
          want_nn += double(a(i, p)) * double(b2(p, j));
          want_tn += -2 * double(at(p, i)) * double(b3(p, j));
        }
        ASSERT_NEAR(nt(i, j), want_nt, tolerance) << k.isa << " nt " << n << "x" << kk << "x" << m;
        ASSERT_NEAR(nn(i, j), 0.5 * want_nn, tolerance) << k.isa << " nn";
        ASSERT_NEAR(tn(i, j), want_tn, 2 * tolerance) << k.isa << " tn_add";
      }
  }
}

TEST(GemmKernels, EachIsaMatchesANaiveProduct) {
  for (const char* isa : {"baseline", "avx512"}) {
    if (const GemmKernels<float>* k = gemm_kernels_for<float>(isa)) check_kernels(*k, 1e-4);
    if (const GemmKernels<double>* k = gemm_kernels_for<double>(isa)) check_kernels(*k, 1e-12);
  }
  ASSERT_NE(gemm_kernels_for<float>("baseline"), nullptr);
  EXPECT_EQ(gemm_kernels_for<float>("sse1"), nullptr);
}

TEST(GemmKernels, TheProductsUseTheCpusBestKernels) {
  const bool forced = std::getenv("STRIDER_GEMM_ISA") != nullptr;
  const GemmKernels<float>* avx512 = gemm_kernels_for<float>("avx512");
  EXPECT_STREQ(gemm_kernels<float>().isa, avx512 && !forced ? "avx512" : "baseline");
  // Either way a product through nn/gemm.h is the naive one, whatever the thread count's blocks.
  std::mt19937 rng(3);
  const Matrix<float> a = random_matrix<float>(100, 40, rng), b = random_matrix<float>(30, 40, rng);
  Matrix<float> c;
  gemm_nt(a, b, c);
  EXPECT_LT((c - a * b.transpose()).cwiseAbs().maxCoeff(), 1e-4);
}

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
// The sanitized build compiles the kernels without ASan's instrumentation
// and checks their regions instead (nn/gemm_kernels_impl.h): a caller that
// claims one row more than its buffer holds is still a heap-buffer-overflow,
// for every kernel of every ISA, reading or writing.
TEST(GemmKernels, SanitizedBuildReportsAnOperandPastItsBuffer) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  for (const char* isa : {"baseline", "avx512"}) {
    const GemmKernels<float>* k = gemm_kernels_for<float>(isa);
    if (!k) continue;
    std::vector<float> a(4 * 3, 1.f), b(2 * 3, 1.f), c(4 * 2, 0.f);
    k->nt(a.data(), 3, b.data(), 3, c.data(), 2, 4, 3, 2, 1.f);  // in bounds: no report
    EXPECT_DEATH(k->nt(a.data(), 3, b.data(), 3, c.data(), 2, 5, 3, 2, 1.f), "heap-buffer-overflow") << isa << " nt";
    EXPECT_DEATH(k->nn(a.data(), 3, b.data(), 2, c.data(), 2, 4, 3, 3, 1.f), "heap-buffer-overflow") << isa << " nn";
    EXPECT_DEATH(k->tn_add(a.data(), 4, c.data(), 2, b.data(), 2, 4, 3, 2, 1.f), "heap-buffer-overflow") << isa << " tn_add writes";
  }
}
#endif
#endif

}  // namespace
}  // namespace strider::nn
