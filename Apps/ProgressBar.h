#pragma once
// A progress bar on stderr when it is a terminal; silent in pipes and with --quiet.
#include <string>

namespace tagmesh::app {

class ProgressBar {
public:
  explicit ProgressBar(bool quiet);
  ~ProgressBar();
  void update(const std::string& stage, double fraction);
  void finish();

private:
  bool enabled_ = false;
  bool drawn_ = false;
  int lastPercent_ = -1;
  std::string lastStage_;
};

} // namespace tagmesh::app
