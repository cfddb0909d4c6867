// How long a big scene takes to parse and evaluate: a generated ~10 MB script of about
// 200 000 statements (loops unrolled, every kind of statement the corpus uses), through
// parseText and evaluate. Target (issue 3): under 1 s on a 2-core machine.
#include "grammar/parser.hpp"
#include "interpreter/interpreter.hpp"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>

namespace {

// About 10 MB: each group below is ~2.6 kB and ~55 statements; 6300 groups.
std::string generatedScene(int groups) {
  std::string text;
  text.reserve(static_cast<size_t>(groups) * 2700);
  text += "! generated for the parse benchmark\n"
          "light 10 20 30 1 1 1\nbackground .1 .1 .2\nglobalAmbient .2 .2 .2\n"
          "def leg { push translate 0 .15 0 scale .01 .15 .01 cube pop }\n";
  char line[256];
  for (int g = 0; g < groups; ++g) {
    const double x = g * 0.125;
    for (int k = 0; k < 10; ++k) {
      std::snprintf(line, sizeof line,
                    "push translate %.6f %.6f %.6f rotate %.3f 0.000000 1.000000 0.000000 "
                    "scale %.5f %.5f %.5f cube pop ! part %d.%d\n",
                    x, 0.25 * k, -1.5 * k, 7.5 * k, 0.3, 0.4 + 0.01 * k, 0.3, g, k);
      text += line;
    }
    std::snprintf(line, sizeof line,
                  "ambient %.4f .1 .1 diffuse .8 %.4f .2 specular .5 .5 .5 specularExponent %d\n",
                  0.001 * (g % 997), 0.0007 * (g % 1000), 10 + g % 50);
    text += line;
    std::snprintf(line, sizeof line,
                  "push translate %.6f 0 0 use leg translate 0 0 -.55 use leg pop\n", x);
    text += line;
    std::snprintf(line, sizeof line, "push translate %.6f 1.25 0 scale .2 .2 .2 sphere pop\n", x);
    text += line;
  }
  return text;
}

void BM_ParseAndEvaluateTenMegabyteScene(benchmark::State& state) {
  const std::string text = generatedScene(6300);
  size_t objects = 0;
  for (auto _ : state) {
    const hillray::ast::Program program = hillray::parseText(text, "generated.sdl");
    const hillray::Evaluation evaluation = hillray::evaluate(program);
    objects = evaluation.scene.objects.size();
    benchmark::DoNotOptimize(objects);
  }
  state.counters["megabytes"] = static_cast<double>(text.size()) / 1e6;
  state.counters["objects"] = static_cast<double>(objects);
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_ParseAndEvaluateTenMegabyteScene)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_ParseOnlyTenMegabyteScene(benchmark::State& state) {
  const std::string text = generatedScene(6300);
  for (auto _ : state) {
    const hillray::ast::Program program = hillray::parseText(text, "generated.sdl");
    benchmark::DoNotOptimize(program.statements.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_ParseOnlyTenMegabyteScene)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
