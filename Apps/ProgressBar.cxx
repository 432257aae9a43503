#include "ProgressBar.h"

#include <algorithm>
#include <cstdio>
#include <unistd.h>

namespace tagmesh::app {

ProgressBar::ProgressBar(bool quiet) : enabled_(!quiet && ::isatty(STDERR_FILENO)) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::update(const std::string& stage, double fraction)
{
  if (!enabled_)
    return;
  const int percent = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 100 + 0.5);
  if (percent == lastPercent_ && stage == lastStage_)
    return;
  lastPercent_ = percent;
  lastStage_ = stage;
  constexpr int width = 30;
  const int filled = percent * width / 100;
  std::fprintf(stderr, "\r[%.*s%*s] %3d%% %-40.40s", filled, "##############################", width - filled, "",
               percent, stage.c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressBar::finish()
{
  if (drawn_)
    std::fprintf(stderr, "\r%*s\r", 80, "");
  drawn_ = false;
}

} // namespace tagmesh::app
