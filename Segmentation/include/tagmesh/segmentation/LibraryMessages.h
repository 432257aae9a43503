#pragma once
// ITK and GDCM print warnings and errors of their own to stderr (a DICOM with zero spacing, a
// file GDCM cannot parse). TagMesh turns every problem into one error line of its own, so the
// command hides theirs unless --verbose.

namespace tagmesh {

/// Shows (true, the default) or hides (false) ITK's, GDCM's and VNL's own messages.
void setLibraryMessages(bool show);

} // namespace tagmesh
