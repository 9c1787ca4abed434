// Google Benchmark: the NEON mismatch kernel against its scalar twin on one
// 320x240 bit-packed silhouette (figures, not a test).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "algo/image/bit_mask.hpp"
#include "algo/image/mismatch_count.hpp"

namespace stridecam {
namespace {

std::vector<std::uint64_t> random_words(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::uint64_t> v(n);
  for (auto& w : v)
    w = rng();
  return v;
}

template <std::uint64_t (*Kernel)(const std::uint64_t*, const std::uint64_t*, std::size_t)>
void BM_MismatchCount(benchmark::State& state) {
  const std::size_t words = BitMaskView::words_for(320, 240);
  const auto a = random_words(words, 1), b = random_words(words, 2);
  for (auto _ : state)
    benchmark::DoNotOptimize(Kernel(a.data(), b.data(), words));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * words * 16));
}

BENCHMARK(BM_MismatchCount<mismatch_count_scalar>)->Name("mismatch_count/scalar/320x240");
BENCHMARK(BM_MismatchCount<mismatch_count_neon>)->Name("mismatch_count/neon/320x240");

}  // namespace
}  // namespace stridecam

BENCHMARK_MAIN();
