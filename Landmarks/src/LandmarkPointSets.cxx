#include "tagmesh/landmarks/LandmarkPointSets.h"

#include "tagmesh/segmentation/PointSetVtp.h"

#include <algorithm>

namespace tagmesh {

int landmarkLabelCode(const std::string& label)
{
  static const std::vector<std::string> codes{"SA/endo", "SA/epi", "LA/endo", "LA/epi", "LA/apex"};
  const auto it = std::find(codes.begin(), codes.end(), label);
  return it == codes.end() ? -1 : static_cast<int>(it - codes.begin());
}

void writeLandmarkPointSets(const std::vector<LandmarkPair>& pairs, const std::filesystem::path& imagePath,
                            const std::filesystem::path& modelPath)
{
  std::vector<std::string> slices;
  std::vector<Eigen::Vector3d> image, model;
  std::vector<IntPointArray> arrays{{"id", {}}, {"label", {}}, {"slice", {}}, {"index", {}}};
  for (const LandmarkPair& p : pairs) {
    auto it = std::find(slices.begin(), slices.end(), p.slice);
    if (it == slices.end())
      it = slices.insert(slices.end(), p.slice);
    image.push_back(p.image);
    model.push_back(p.model);
    arrays[0].values.push_back(p.id);
    arrays[1].values.push_back(landmarkLabelCode(p.label));
    arrays[2].values.push_back(it - slices.begin());
    arrays[3].values.push_back(p.index);
  }
  writePointSetVtp(imagePath, image, arrays);
  writePointSetVtp(modelPath, model, arrays);
}

} // namespace tagmesh
