// siglab_rim_bench: how SSG's reward model sees rare reward levels, on the synthetic sparse task of
// tests/support/sparse_rim_task.hpp (a strip of collision and a disc of goal, each `share` of the
// states), 3,000 SSG updates of 256 (64/64 networks), held-out recall and precision per level for
// RIM l1 (the paper's) and the levels classifier with each class weighting and confidence. It
// prints a table; it asserts nothing. Run: ./build/bin/siglab_rim_bench
#include "sparse_rim_task.hpp"

#include <cstdio>
#include <utility>

using namespace siglab;

int main() {
  std::printf("%-6s %-16s %5s | %-22s | %-22s | %9s %6s\n", "share", "rim", "conf", "recall coll/step/goal",
              "precision coll/step/goal", "uncertain", "L_R");
  const std::pair<const char*, sig::RimWeights> weights[] = {
      {"balanced", sig::RimWeights::balanced}, {"sqrt", sig::RimWeights::sqrt}, {"none", sig::RimWeights::none}};
  for (float share : {0.02f, 0.005f}) {
    const test::SparseData train = test::make_sparse_data(20000, share, 1), held = test::make_sparse_data(20000, share, 2);
    auto row = [&](const char* name, float conf, const test::SparseRimResult& r) {
      std::printf("%-6.3f %-16s %5.2f | %6.3f %6.3f %6.3f   | %6.3f %6.3f %6.3f   | %9.4f %6.3f\n", share, name, conf,
                  r.recall[0], r.recall[1], r.recall[2], r.precision[0], r.precision[1], r.precision[2], r.uncertain,
                  r.l_r);
    };
    row("l1", 0.01f, test::train_sparse_rim(sig::RimKind::l1, sig::RimWeights::none, 0.01f, train, held));
    for (const auto& [name, w] : weights)
      for (float conf : {0.5f, 0.9f}) {
        const std::string label = std::string("levels ") + name;
        row(label.c_str(), conf, test::train_sparse_rim(sig::RimKind::levels, w, conf, train, held));
      }
  }
}
