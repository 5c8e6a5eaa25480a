// BM_DqnUpdate: gradient updates of the DQN at the default batch (items = updates).
// BM_Gemm: one plain product in the learner's kernel with the same number of multiply-adds as
// one update, its floor (items = such products); BM_GemmEigen: the same product through Eigen as
// this build compiles it. BM_GreedyAction: the greedy action for one observation;
// BM_WeightRead: reading every weight of that network once, its floor (items = networks read).

#include <benchmark/benchmark.h>

#include <random>

#include "kernels.hpp"
#include "tsd/learning/dqn.hpp"
#include "tsd/learning/presets.hpp"

namespace {

using namespace tsd::learning;

// The default (fast) preset's network, batch and loss.
const int kBatch = static_cast<int>(fast_preset().batch);

DqnConfig bench_config() {
  return fast_preset().dqn;
}

/// Multiply-adds of one update: active forward and backward (weights and, past the first layer,
/// inputs) on the batch, and the target's and (Double DQN) the active's forward on s′.
double update_macs(const DqnConfig& c) {
  std::vector<int> sizes{c.network.inputs};
  sizes.insert(sizes.end(), c.network.hidden.begin(), c.network.hidden.end());
  sizes.push_back(c.network.outputs);
  double macs = 0;
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
    const double layer = static_cast<double>(sizes[l]) * sizes[l + 1] * kBatch;
    const int passes = 1 + 1 + (l > 0 ? 1 : 0) + 1 + (c.double_dqn ? 1 : 0);
    macs += passes * layer;
  }
  return macs;
}

/// One update of `c` at batch `batch` on a filled replay memory, on `threads` threads.
void run_update(benchmark::State& state, const DqnConfig& c, int batch_size, int threads = 1) {
  DqnLearner dqn(c, 1);
  dqn.set_threads(threads);
  ReplayBuffer replay(4096, 18);
  std::mt19937_64 rng(2);
  std::vector<float> s(18);
  std::vector<float> s2(18);
  for (int i = 0; i < 4096; ++i) {
    for (auto& v : s) v = static_cast<float>(rng() % 1000) / 500.0f - 1.0f;
    for (auto& v : s2) v = static_cast<float>(rng() % 1000) / 500.0f - 1.0f;
    replay.add(s, static_cast<int>(rng() % 8), 0.01f, s2, i % 100 == 0 ? 0.0f : 0.99f);
  }
  Batch batch;
  replay.sample(static_cast<std::size_t>(batch_size), rng, batch);
  for (auto _ : state) benchmark::DoNotOptimize(dqn.update(batch));
  state.SetItemsProcessed(state.iterations());
}

/// The paper preset's update (Table 2: 4 × 256, batch 512), for what --preset paper costs.
void BM_DqnUpdatePaper(benchmark::State& state) {
  const TrainConfig p = paper_preset();
  run_update(state, p.dqn, static_cast<int>(p.batch));
}
BENCHMARK(BM_DqnUpdatePaper)->Unit(benchmark::kMillisecond);

void BM_DqnUpdate(benchmark::State& state) {
  const DqnConfig c = bench_config();
  run_update(state, c, kBatch);
  state.counters["GFLOP/s"] =
      benchmark::Counter(2 * update_macs(c) * static_cast<double>(state.iterations()) / 1e9,
                         benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DqnUpdate);

/// Both presets' updates on several threads (tsdtrain --threads N), `range(0)` = preset (0 fast,
/// 1 paper), `range(1)` = threads.
void BM_DqnUpdateThreads(benchmark::State& state) {
  const TrainConfig p = state.range(0) == 0 ? fast_preset() : paper_preset();
  run_update(state, p.dqn, static_cast<int>(p.batch), static_cast<int>(state.range(1)));
}
BENCHMARK(BM_DqnUpdateThreads)
    ->ArgNames({"paper", "threads"})
    ->Args({0, 1})
    ->Args({0, 2})
    ->Args({1, 1})
    ->Args({1, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

/// The update's dominant product, a hidden layer on the batch (256 × 256 by 256 × batch), and
/// how many of them make one update's multiply-adds.
struct GemmShape {
  int m;
  int n;
  int k;
  double per_update;
};
GemmShape gemm_shape() {
  const int w = bench_config().network.hidden.front();
  return {w, kBatch, w, update_macs(bench_config()) / (static_cast<double>(w) * w * kBatch)};
}

void BM_Gemm(benchmark::State& state) {
  const GemmShape s = gemm_shape();
  const Eigen::MatrixXf a = Eigen::MatrixXf::Random(s.m, s.k);
  const Eigen::MatrixXf b = Eigen::MatrixXf::Random(s.k, s.n);
  Eigen::MatrixXf c(s.m, s.n);
  const kernels::Gemm g{.m = s.m,
                        .n = s.n,
                        .k = s.k,
                        .a = a.data(),
                        .lda = s.m,
                        .b = b.data(),
                        .ldb = s.k,
                        .c = c.data(),
                        .ldc = s.m};
  for (auto _ : state) {
    kernels::gemm(g);
    benchmark::DoNotOptimize(c.data());
  }
  state.SetItemsProcessed(
      static_cast<std::int64_t>(static_cast<double>(state.iterations()) / s.per_update));
  state.SetLabel(kernels::isa_name(kernels::active_isa()));
  state.counters["GFLOP/s"] =
      benchmark::Counter(2.0 * s.m * s.n * s.k * static_cast<double>(state.iterations()) / 1e9,
                         benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Gemm);

/// BM_Gemm's product split over `range(0)` threads as tsdtrain --threads splits it.
void BM_GemmThreads(benchmark::State& state) {
  const GemmShape s = gemm_shape();
  const Eigen::MatrixXf a = Eigen::MatrixXf::Random(s.m, s.k);
  const Eigen::MatrixXf b = Eigen::MatrixXf::Random(s.k, s.n);
  Eigen::MatrixXf c(s.m, s.n);
  const kernels::Gemm g{.m = s.m,
                        .n = s.n,
                        .k = s.k,
                        .a = a.data(),
                        .lda = s.m,
                        .b = b.data(),
                        .ldb = s.k,
                        .c = c.data(),
                        .ldc = s.m};
  for (auto _ : state) {
    kernels::gemm(g, static_cast<int>(state.range(0)));
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["GFLOP/s"] =
      benchmark::Counter(2.0 * s.m * s.n * s.k * static_cast<double>(state.iterations()) / 1e9,
                         benchmark::Counter::kIsRate);
}
BENCHMARK(BM_GemmThreads)->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime();

void BM_GemmEigen(benchmark::State& state) {
  const GemmShape s = gemm_shape();
  const Eigen::MatrixXf a = Eigen::MatrixXf::Random(s.m, s.k);
  const Eigen::MatrixXf b = Eigen::MatrixXf::Random(s.k, s.n);
  Eigen::MatrixXf c(s.m, s.n);
  for (auto _ : state) {
    c.noalias() = a * b;
    benchmark::DoNotOptimize(c.data());
  }
  state.SetItemsProcessed(
      static_cast<std::int64_t>(static_cast<double>(state.iterations()) / s.per_update));
  state.counters["GFLOP/s"] =
      benchmark::Counter(2.0 * s.m * s.n * s.k * static_cast<double>(state.iterations()) / 1e9,
                         benchmark::Counter::kIsRate);
}
BENCHMARK(BM_GemmEigen);

void BM_GreedyAction(benchmark::State& state) {
  DqnLearner dqn(bench_config(), 1);
  const Eigen::VectorXf obs = Eigen::VectorXf::Random(18);
  for (auto _ : state) benchmark::DoNotOptimize(dqn.greedy_action(obs));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_GreedyAction);

void BM_WeightRead(benchmark::State& state) {
  const Mlp net(bench_config().network, 1);
  std::vector<float> sums(256);
  double bytes = 0;
  for (const auto& w : net.params().weights) bytes += 4.0 * static_cast<double>(w.size());
  for (auto _ : state) {
    for (const auto& w : net.params().weights) {
      sums.resize(static_cast<std::size_t>(w.rows()));
      kernels::row_sums(static_cast<int>(w.rows()), static_cast<int>(w.cols()), w.data(),
                        static_cast<int>(w.rows()), sums.data());
    }
    benchmark::DoNotOptimize(sums.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.SetBytesProcessed(
      static_cast<std::int64_t>(bytes * static_cast<double>(state.iterations())));
}
BENCHMARK(BM_WeightRead);

}  // namespace
