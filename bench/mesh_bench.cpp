// Google Benchmark: egg mesh generation against the memory-bandwidth floor (memset/memcpy of the
// same bytes, memset on one core and on all), and a subdivision change (generation + upload) on the headless
// GL context.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/egg.hpp"
#include "gl/loader.hpp"
#include "gl/mesh_buffers.hpp"
#include "gl/renderer.hpp"
#include "platform/egl_context.hpp"

namespace {

using eggshade::EggMesh;
using eggshade::EggVertex;

// What buildEggMesh writes for subdivisions n: the vertex array and the index array.
std::size_t meshBytes(int n) {
  return eggshade::eggVertexCount(n) * sizeof(EggVertex) +
         3 * eggshade::eggTriangleCount(n) * sizeof(std::uint32_t);
}

// Every benchmark reports per second both the bytes and the egg's vertices, so the generation and
// the floors can be read against each other in either unit.
void setCounters(benchmark::State& state, int n) {
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * meshBytes(n)));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * eggshade::eggVertexCount(n)));
  state.counters["vertices"] = static_cast<double>(eggshade::eggVertexCount(n));
  state.counters["MB"] = static_cast<double>(meshBytes(n)) / 1e6;
}

void BM_MeshGeneration(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  EggMesh mesh;
  eggshade::buildEggMesh(n, mesh);  // the storage is reused from here on, as the viewer does
  for (auto _ : state) {
    eggshade::buildEggMesh(n, mesh);
    benchmark::DoNotOptimize(mesh.vertices.data());
    benchmark::DoNotOptimize(mesh.indices.data());
    benchmark::ClobberMemory();
  }
  setCounters(state, n);
}

void BM_Memset(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<unsigned char> buffer(meshBytes(n), 1);  // touched: no page faults inside the loop
  unsigned char value = 0;
  for (auto _ : state) {
    std::memset(buffer.data(), ++value, buffer.size());
    benchmark::DoNotOptimize(buffer.data());
    benchmark::ClobberMemory();
  }
  setCounters(state, n);
}

// memset split over the same threads buildEggMesh uses from N = 512: the floor of writing the
// bytes with every core, to set the parallel generation against.
void BM_MemsetAllCores(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<unsigned char> buffer(meshBytes(n), 1);
  const std::size_t threads = std::clamp(std::thread::hardware_concurrency(), 1u, 8u);
  unsigned char value = 0;
  for (auto _ : state) {
    ++value;
    auto slice = [&](std::size_t t) {
      const std::size_t first = buffer.size() * t / threads, last = buffer.size() * (t + 1) / threads;
      std::memset(buffer.data() + first, value, last - first);
    };
    std::vector<std::thread> workers;  // this thread and threads − 1 more, as buildEggMesh
    for (std::size_t t = 1; t < threads; ++t) workers.emplace_back(slice, t);
    slice(0);
    for (std::thread& worker : workers) worker.join();
    benchmark::DoNotOptimize(buffer.data());
    benchmark::ClobberMemory();
  }
  setCounters(state, n);
}

void BM_Memcpy(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<unsigned char> source(meshBytes(n), 1), destination(meshBytes(n), 2);
  for (auto _ : state) {
    std::memcpy(destination.data(), source.data(), source.size());
    benchmark::DoNotOptimize(destination.data());
    benchmark::ClobberMemory();
  }
  setCounters(state, n);
}

// One core context and the egg's GPU buffers for the GL benchmarks; the buffers go before the context.
struct GlFixture {
  eggshade::HeadlessContext context;
  std::optional<eggshade::MeshBuffers> buffers;
  GlFixture() {
    if (!eggshade::loadGlFunctions(&eggshade::HeadlessContext::getProcAddress))
      throw std::runtime_error("no GL 3.3 core context");
    buffers.emplace();
  }
  ~GlFixture() { buffers.reset(); }
};
GlFixture& gl() {
  static GlFixture fixture;
  return fixture;
}

// The subdivisions slider moving by one step: a new mesh generated (into the storage of the last
// one, as EggMeshCache does) and uploaded, finished. Iterations alternate between N and N + 2.
void BM_SubdivisionChange(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  eggshade::MeshBuffers& buffers = *gl().buffers;
  eggshade::EggMesh mesh = eggshade::buildEggMesh(n + 2);
  int next = n;
  for (auto _ : state) {
    eggshade::buildEggMesh(next, mesh);
    buffers.upload(mesh);
    eggshade::Renderer::finish();
    next = next == n ? n + 2 : n;
  }
  setCounters(state, n);
}

}  // namespace

// Wall time throughout: the generation runs on several threads from N = 512.
BENCHMARK(BM_MeshGeneration)
    ->Arg(64)
    ->Arg(256)
    ->Arg(1024)
    ->Arg(2048)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_Memset)->Arg(64)->Arg(256)->Arg(1024)->Arg(2048)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MemsetAllCores)->Arg(1024)->Arg(2048)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Memcpy)->Arg(64)->Arg(256)->Arg(1024)->Arg(2048)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SubdivisionChange)->Arg(64)->Arg(128)->Arg(256)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
