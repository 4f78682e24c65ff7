// Google Benchmark: scene parsing time against the input's size, for the shapes that were
// quadratic (issue 13): an array of empty objects, an object of empty objects, 300k lights.
// Linear means the same elements per second at 10k and at 1M (and Complexity's fit says oN); the
// 1 MiB file is the largest a scene may be, refused (a top-level array) after a whole parse.
// For comparison, the same text through nlohmann's callback parser, which the reader used before.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/scene_json.hpp"

namespace {

// "[{},{},…]", "{"k0":{},"k1":{},…}" or "{"lights":[{},…]}" with n elements.
std::string arrayOfObjects(std::int64_t n) {
  std::string text = "[";
  for (std::int64_t k = 0; k < n; ++k) text += k ? ",{}" : "{}";
  return text + "]";
}
std::string objectOfObjects(std::int64_t n) {
  std::string text = "{";
  for (std::int64_t k = 0; k < n; ++k) text += (k ? ",\"k" : "\"k") + std::to_string(k) + "\":{}";
  return text + "}";
}
std::string lights(std::int64_t n) { return "{\"lights\":" + arrayOfObjects(n) + "}"; }

template <std::string (*Make)(std::int64_t)>
void BM_Parse(benchmark::State& state) {
  const std::string text = Make(state.range(0));
  for (auto _ : state) {
    try {
      benchmark::DoNotOptimize(eggshade::parseScene(text, "bench.json"));
    } catch (const eggshade::SceneError& e) {
      benchmark::DoNotOptimize(e.what());  // every one of these is refused, after the whole parse
    }
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(text.size()));
  state.SetComplexityN(state.range(0));
}

// The parser used before: nlohmann's callback parser, whose end_object scans the whole parent
// for discarded values, with a callback that keeps everything (the scene reader's did).
template <std::string (*Make)(std::int64_t)>
void BM_NlohmannCallbackParser(benchmark::State& state) {
  const std::string text = Make(state.range(0));
  const nlohmann::json::parser_callback_t keep = [](int, nlohmann::json::parse_event_t, nlohmann::json&) {
    return true;
  };
  for (auto _ : state) benchmark::DoNotOptimize(nlohmann::json::parse(text, keep));
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetComplexityN(state.range(0));
}

// The largest file a scene may be: a 1 MiB "[{},{},…]" read from disk and refused.
void BM_LoadOneMiBFileRefused(benchmark::State& state) {
  const std::string path = "/tmp/eggshade-parse-bench-" + std::to_string(::getpid()) + ".json";
  std::string text = arrayOfObjects((eggshade::kMaxSceneFileBytes - 2) / 3);
  std::ofstream(path, std::ios::binary) << text;
  for (auto _ : state) {
    try {
      eggshade::loadSceneFile(path);
      state.SkipWithError("a 1 MiB top-level array was accepted");
    } catch (const eggshade::SceneError& e) {
      benchmark::DoNotOptimize(e.what());
    }
  }
  state.counters["file_bytes"] = static_cast<double>(text.size());
  std::remove(path.c_str());
}

}  // namespace

BENCHMARK_TEMPLATE(BM_Parse, arrayOfObjects)
    ->RangeMultiplier(10)
    ->Range(10000, 1000000)
    ->Complexity(benchmark::oN)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_Parse, objectOfObjects)
    ->RangeMultiplier(10)
    ->Range(10000, 1000000)
    ->Complexity(benchmark::oN)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_Parse, lights)
    ->RangeMultiplier(10)
    ->Range(10000, 1000000)
    ->Complexity(benchmark::oN)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_NlohmannCallbackParser, arrayOfObjects)
    ->Arg(10000)
    ->Arg(30000)
    ->Arg(100000)
    ->Complexity()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(BM_LoadOneMiBFileRefused)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
