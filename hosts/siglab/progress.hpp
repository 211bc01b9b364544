// The progress line a run shows on a terminal, and the summary it prints at the end.
#pragma once

#include <siglab/run/trainer.hpp>

#include <string>

namespace siglab::cli {

// "t 12000/50000 24% | env steps 12000 | eval -180.3 success 0.00 | 850 t/s | ETA 0:45"
std::string progress_line(const run::Progress& p);

// Rewrites one line on stderr at most every 0.25 s, only when stderr is a terminal.
class ProgressPrinter {
 public:
  ProgressPrinter();
  void update(const run::Progress& p);
  void finish();

 private:
  bool tty_;
  double last_ = -1.0;
  bool printed_ = false;
};

}  // namespace siglab::cli
