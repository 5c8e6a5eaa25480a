// BM_DqnUpdate: gradient updates of the DQN at the default batch (items = updates).
// BM_Gemm: one plain Eigen product with the same number of multiply-adds as one update, its
// floor (items = such products).

#include <benchmark/benchmark.h>

#include <random>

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

/// One update of `c` at batch `batch` on a filled replay memory.
void run_update(benchmark::State& state, const DqnConfig& c, int batch_size) {
  DqnLearner dqn(c, 1);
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

void BM_Gemm(benchmark::State& state) {
  const double macs = update_macs(bench_config());
  const int m = bench_config().network.hidden.front();
  const int n = kBatch;
  const int k = static_cast<int>(macs / (static_cast<double>(m) * n));
  const Eigen::MatrixXf a = Eigen::MatrixXf::Random(m, k);
  const Eigen::MatrixXf b = Eigen::MatrixXf::Random(k, n);
  Eigen::MatrixXf c(m, n);
  for (auto _ : state) {
    c.noalias() = a * b;
    benchmark::DoNotOptimize(c.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["GFLOP/s"] = benchmark::Counter(
      2.0 * m * n * k * static_cast<double>(state.iterations()) / 1e9, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Gemm);

void BM_GreedyAction(benchmark::State& state) {
  DqnLearner dqn(bench_config(), 1);
  const Eigen::VectorXf obs = Eigen::VectorXf::Random(18);
  for (auto _ : state) benchmark::DoNotOptimize(dqn.greedy_action(obs));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_GreedyAction);

}  // namespace
