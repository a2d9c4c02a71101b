// Google Benchmark measurements of the kernels of a time step, at the etalon's sizes:
//   3D:       73080 DOFs, 14 superdiagonals;  vertical plane: 48748 DOFs, 9 superdiagonals.
// Run: build/bench/catenary-kernel-bench [--benchmark_filter=...]
// BM_EtalonStep times whole steps of the etalon (22 spans, 320 km/h, two pantographs).
#include "bench/Bench.h"
#include "dynamics/TransientSolver.h"
#include "fem/BandMatrix.h"
#include "fem/Mesh.h"
#include "io/ModelIO.h"
#include "statics/StaticSolver.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <vector>

namespace {

using catenary::BandCholesky;
using catenary::BandMatrix;

// A symmetric positive definite band matrix with the etalon's size and bandwidth.
BandMatrix spdBand(int n, int kd, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    BandMatrix a(n, kd);
    for (int j = 0; j < n; ++j) {
        for (int i = std::max(0, j - kd); i < j; ++i) {
            a.add(i, j, u(rng));
        }
        a.add(j, j, 2.0 * kd + 1.0);
    }
    return a;
}

std::vector<double> smoothVector(int n, double k) {
    std::vector<double> x(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        x[static_cast<std::size_t>(i)] = std::sin(k * i);
    }
    return x;
}

double bandBytes(int n, int kd) { return 8.0 * n * (kd + 1); }

void BM_BandPairProduct(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0)), kd = static_cast<int>(state.range(1));
    const BandMatrix K = spdBand(n, kd, 1), M = spdBand(n, kd, 2);
    const std::vector<double> x = smoothVector(n, 0.01), v = smoothVector(n, 0.02);
    std::vector<double> y(static_cast<std::size_t>(n), 0.0);
    for (auto _ : state) {
        K.multiplyAddPair(1.0, x.data(), 0.3, M, v.data(), y.data());
        benchmark::DoNotOptimize(y.data());
        benchmark::ClobberMemory();
    }
    state.SetBytesProcessed(static_cast<int64_t>(static_cast<double>(state.iterations()) * 2.0 * bandBytes(n, kd)));
}

void BM_BandSolve(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0)), kd = static_cast<int>(state.range(1));
    BandCholesky chol;
    if (chol.factorize(spdBand(n, kd, 3)) != 0) {
        state.SkipWithError("not positive definite");
        return;
    }
    const std::vector<double> b = smoothVector(n, 0.01);
    std::vector<double> x = b;
    for (auto _ : state) {
        chol.solveInPlace(x.data());
        benchmark::DoNotOptimize(x.data());
        benchmark::ClobberMemory();
    }
    // The factor is read twice: forward and backward.
    state.SetBytesProcessed(static_cast<int64_t>(static_cast<double>(state.iterations()) * 2.0 * bandBytes(n, kd)));
}

void BM_BandFactorize(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0)), kd = static_cast<int>(state.range(1));
    const BandMatrix a = spdBand(n, kd, 4);
    BandCholesky chol;
    for (auto _ : state) {
        benchmark::DoNotOptimize(chol.factorize(a));
    }
}

// A dropper toggle in the middle of the line: the factor is recomputed from there on.
void BM_BandRefactorizeFromMiddle(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0)), kd = static_cast<int>(state.range(1));
    const BandMatrix a = spdBand(n, kd, 5);
    BandCholesky chol;
    chol.factorize(a);
    for (auto _ : state) {
        benchmark::DoNotOptimize(chol.refactorize(a, n / 2));
    }
}

// One time step of the etalon (statics solved once, outside the timing).
void BM_EtalonStep(benchmark::State& state) {
    const catenary::Plane plane = state.range(0) == 0 ? catenary::Plane::Full3D : catenary::Plane::Vertical;
    struct Prepared {
        catenary::Model model;
        catenary::Mesh mesh;
        catenary::StaticResult statics;
    };
    static std::map<int, std::unique_ptr<Prepared>> cache;
    std::unique_ptr<Prepared>& p = cache[static_cast<int>(state.range(0))];
    if (!p) {
        p = std::make_unique<Prepared>();
        const catenary::Model etalon =
            catenary::loadModel(CATENARY_SOURCE_DIR "/samples/benchmark-ac-55m-320.json");
        p->model = catenary::bench::benchmarkCase(etalon, 22, plane, 10.0);
        p->mesh = catenary::buildMesh(p->model);
        p->statics = catenary::solveStatics(p->model, p->mesh);
    }
    auto solver = std::make_unique<catenary::TransientSolver>(p->model, p->mesh, p->statics);
    int done = 0;
    for (auto _ : state) {
        if (done == solver->stepCount()) {
            state.PauseTiming();
            solver = std::make_unique<catenary::TransientSolver>(p->model, p->mesh, p->statics);
            done = 0;
            state.ResumeTiming();
        }
        solver->step();
        ++done;
    }
    state.counters["DOFs"] = solver->dofCount();
    state.counters["real_time_factor"] =
        benchmark::Counter(solver->timeStep() * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    state.SetItemsProcessed(state.iterations());
}

void etalonSizes(benchmark::internal::Benchmark* b) {
    b->Args({73080, 14})->Args({48748, 9})->Unit(benchmark::kMicrosecond);
}

} // namespace

BENCHMARK(BM_BandPairProduct)->Apply(etalonSizes);
BENCHMARK(BM_BandSolve)->Apply(etalonSizes);
BENCHMARK(BM_BandFactorize)->Apply(etalonSizes);
BENCHMARK(BM_BandRefactorizeFromMiddle)->Apply(etalonSizes);
BENCHMARK(BM_EtalonStep)->Arg(0)->Arg(1)->ArgName("vertical")->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
