#include "tagmesh/segmentation/SeriesRole.h"

#include <cctype>
#include <regex>
#include <vector>

namespace tagmesh {
namespace {

// Lower-case words of the name: runs of letters and digits, and letter/digit boundaries kept
// together ("SA_3" -> "sa", "3"; "cine2ch" -> "cine2ch").
std::vector<std::string> words(const std::string& name)
{
  std::vector<std::string> out(1);
  for (char c : name) {
    if (std::isalnum(static_cast<unsigned char>(c)))
      out.back() += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!out.back().empty())
      out.emplace_back();
  }
  if (out.back().empty())
    out.pop_back();
  return out;
}

} // namespace

std::optional<SliceRole> roleFromSeriesName(const std::string& name)
{
  static const std::regex shortAxis("sax?\\d*"), longAxis("(cine)?([234]ch|ch[234])\\d*|lvot\\d*|lax\\d*|la\\d*");
  bool sa = false, la = false;
  const std::vector<std::string> w = words(name);
  for (std::size_t k = 0; k < w.size(); ++k) {
    const bool axisNext = k + 1 < w.size() && w[k + 1] == "axis";
    sa = sa || std::regex_match(w[k], shortAxis) || (w[k] == "short" && axisNext) || w[k] == "shortaxis";
    la = la || std::regex_match(w[k], longAxis) || (w[k] == "long" && axisNext) || w[k] == "longaxis";
  }
  if (sa == la)
    return std::nullopt;
  return sa ? SliceRole::SA : SliceRole::LA;
}

} // namespace tagmesh
