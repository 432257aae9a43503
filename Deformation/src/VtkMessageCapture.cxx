#include "tagmesh/deformation/VtkMessageCapture.h"

#include <vtkLogger.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>

namespace {

class CapturingWindow : public vtkOutputWindow {
public:
  static CapturingWindow* New();
  vtkTypeMacro(CapturingWindow, vtkOutputWindow);
  void DisplayText(const char* text) override
  {
    if (this->GetCurrentMessageType() == MESSAGE_TYPE_ERROR || this->GetCurrentMessageType() == MESSAGE_TYPE_WARNING ||
        this->GetCurrentMessageType() == MESSAGE_TYPE_GENERIC_WARNING)
      problems.emplace_back(text ? text : "");
  }
  std::vector<std::string> problems;
};
vtkStandardNewMacro(CapturingWindow);

} // namespace

namespace tagmesh {

VtkMessageCapture::VtkMessageCapture()
{
  previous_ = vtkOutputWindow::GetInstance();
  if (previous_)
    previous_->Register(nullptr);
  window_ = CapturingWindow::New();
  vtkOutputWindow::SetInstance(window_);
}

VtkMessageCapture::~VtkMessageCapture()
{
  vtkOutputWindow::SetInstance(previous_);
  if (previous_)
    previous_->UnRegister(nullptr);
  window_->Delete();
}

const std::vector<std::string>& VtkMessageCapture::problems() const
{
  return static_cast<CapturingWindow*>(window_)->problems;
}

std::string VtkMessageCapture::firstProblem() const
{
  if (problems().empty())
    return "";
  std::string s = problems().front();
  // VTK's text: "ERROR: In <file>, line <n>\n<class> (<address>): <message>\n\n".
  const auto colon = s.rfind("): ");
  if (colon != std::string::npos)
    s = s.substr(colon + 3);
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ' || s.back() == '\r'))
    s.pop_back();
  for (char& c : s)
    if (c == '\n')
      c = ' ';
  if (s.size() > 120)
    s = s.substr(0, 117) + "...";
  return s;
}

void setVtkMessages(bool show)
{
  static vtkSmartPointer<CapturingWindow> sink; // collects and drops everything
  if (show) {
    if (sink && vtkOutputWindow::GetInstance() == sink.GetPointer())
      vtkOutputWindow::SetInstance(nullptr);
    sink = nullptr;
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_INFO);
  } else {
    sink = vtkSmartPointer<CapturingWindow>::New();
    vtkOutputWindow::SetInstance(sink);
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  }
}

} // namespace tagmesh
