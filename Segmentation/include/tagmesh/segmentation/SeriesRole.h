#pragma once
// The role a scanner's series name says (SeriesDescription, as DICOM folders name slices):
// short-axis "sa", "sax", "sa3", "short axis"; long-axis "2ch", "3ch", "4ch", "ch4", "lvot",
// "lax", "la1", "long axis". Words are matched whole ("sagittal" says nothing).
#include "tagmesh/segmentation/StudyManifest.h"

#include <optional>
#include <string>

namespace tagmesh {

/// The role the name says, or none when it says none or both.
std::optional<SliceRole> roleFromSeriesName(const std::string& name);

} // namespace tagmesh
