#pragma once
// VTK reports read problems (a truncated PLY, a corrupt XML file) as messages on its output
// window and often still returns a partial dataset. While a VtkMessageCapture lives, VTK's
// messages are collected instead of printed, so a reader can refuse the file with one error
// line of its own. Captures nest: the previous window is restored on destruction.
#include <string>
#include <vector>

class vtkOutputWindow;

namespace tagmesh {

class VtkMessageCapture {
public:
  VtkMessageCapture();
  ~VtkMessageCapture();
  VtkMessageCapture(const VtkMessageCapture&) = delete;
  VtkMessageCapture& operator=(const VtkMessageCapture&) = delete;

  /// Error and warning texts seen so far (debug text is dropped).
  const std::vector<std::string>& problems() const;
  /// The first problem shortened to its message (no file/line prefix), or "".
  std::string firstProblem() const;

private:
  vtkOutputWindow* previous_ = nullptr;
  vtkOutputWindow* window_ = nullptr;
};

/// Hides (or shows again) VTK's messages and its logger on stderr for the whole process.
void setVtkMessages(bool show);

} // namespace tagmesh
