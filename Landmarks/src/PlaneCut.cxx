#include "tagmesh/landmarks/PlaneCut.h"

#include <algorithm>
#include <array>
#include <map>

namespace tagmesh {
namespace {

struct Crossing {
  int a = 0, b = 0; ///< mesh edge, a < b
  double t = 0;     ///< point = (1 - t) V[a] + t V[b]
  std::vector<int> triangles;
};

Eigen::Vector3d barycentric(const Eigen::MatrixX3i& F, int f, const Crossing& c)
{
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) {
    if (F(f, k) == c.a)
      w[k] += 1 - c.t;
    if (F(f, k) == c.b)
      w[k] += c.t;
  }
  return w;
}

} // namespace

std::vector<CutPolyline> cutByPlane(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const Eigen::Vector3d& point,
                                    const Eigen::Vector3d& normal)
{
  const Eigen::Vector3d n = normal.normalized();
  const Eigen::VectorXd d = (V.rowwise() - point.transpose()) * n;
  std::map<std::pair<int, int>, int> index;
  std::vector<Crossing> nodes;
  std::vector<std::array<int, 2>> triangleNodes(F.rows(), {-1, -1});
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    int found = 0;
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      if ((d[a] >= 0) == (d[b] >= 0))
        continue;
      const auto key = std::minmax(a, b);
      auto it = index.find(key);
      if (it == index.end()) {
        Crossing c;
        c.a = key.first;
        c.b = key.second;
        c.t = d[c.a] / (d[c.a] - d[c.b]);
        it = index.emplace(key, static_cast<int>(nodes.size())).first;
        nodes.push_back(c);
      }
      nodes[it->second].triangles.push_back(static_cast<int>(f));
      if (found < 2)
        triangleNodes[f][found] = it->second;
      ++found;
    }
  }
  auto position = [&](const Crossing& c) -> Eigen::Vector3d {
    return (1 - c.t) * V.row(c.a).transpose() + c.t * V.row(c.b).transpose();
  };

  std::vector<char> used(F.rows(), 0);
  std::vector<CutPolyline> out;
  for (Eigen::Index f0 = 0; f0 < F.rows(); ++f0) {
    if (used[f0] || triangleNodes[f0][0] < 0)
      continue;
    // Walk one way from f0, then (when the cut ends at a boundary) the other way.
    auto walk = [&](int f, int from, std::vector<int>& nodeSeq, std::vector<int>& triSeq) {
      while (f >= 0 && !used[f]) {
        used[f] = 1;
        const int to = triangleNodes[f][0] == from ? triangleNodes[f][1] : triangleNodes[f][0];
        triSeq.push_back(f);
        nodeSeq.push_back(to);
        int next = -1;
        for (int g : nodes[to].triangles)
          if (g != f && !used[g])
            next = g;
        from = to;
        f = next;
      }
    };
    std::vector<int> fwdNodes{triangleNodes[f0][0]}, fwdTris;
    walk(static_cast<int>(f0), triangleNodes[f0][0], fwdNodes, fwdTris);
    const bool closed = fwdNodes.size() > 2 && fwdNodes.back() == fwdNodes.front();
    std::vector<int> nodeSeq, triSeq;
    if (closed) {
      nodeSeq.assign(fwdNodes.begin(), fwdNodes.end() - 1);
      triSeq = fwdTris;
    } else {
      std::vector<int> backNodes, backTris;
      int start = -1;
      for (int g : nodes[fwdNodes.front()].triangles)
        if (!used[g])
          start = g;
      walk(start, fwdNodes.front(), backNodes, backTris);
      nodeSeq.assign(backNodes.rbegin(), backNodes.rend());
      nodeSeq.insert(nodeSeq.end(), fwdNodes.begin(), fwdNodes.end());
      triSeq.assign(backTris.rbegin(), backTris.rend());
      triSeq.insert(triSeq.end(), fwdTris.begin(), fwdTris.end());
    }
    CutPolyline c;
    c.closed = closed;
    c.points.resize(static_cast<Eigen::Index>(nodeSeq.size()), 3);
    for (std::size_t i = 0; i < nodeSeq.size(); ++i)
      c.points.row(static_cast<Eigen::Index>(i)) = position(nodes[nodeSeq[i]]).transpose();
    for (std::size_t s = 0; s < triSeq.size(); ++s) {
      const int f = triSeq[s];
      c.triangles.push_back(f);
      c.segmentStart.push_back(barycentric(F, f, nodes[nodeSeq[s]]));
      c.segmentEnd.push_back(barycentric(F, f, nodes[nodeSeq[(s + 1) % nodeSeq.size()]]));
    }
    out.push_back(std::move(c));
  }
  return out;
}

double enclosedArea(const Eigen::MatrixX3d& P, const Eigen::Vector3d& normal)
{
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (Eigen::Index i = 0; i < P.rows(); ++i)
    sum += P.row(i).transpose().cross(P.row((i + 1) % P.rows()).transpose());
  return 0.5 * std::abs(sum.dot(normal.normalized()));
}

Eigen::Vector3d loopCentroid(const Eigen::MatrixX3d& P)
{
  const Eigen::Vector3d m = P.colwise().mean().transpose();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double area = 0;
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    const Eigen::Vector3d a = P.row(i).transpose(), b = P.row((i + 1) % P.rows()).transpose();
    const double w = (a - m).cross(b - m).norm();
    sum += w * (m + a + b) / 3.0;
    area += w;
  }
  return area > 0 ? Eigen::Vector3d(sum / area) : m;
}

} // namespace tagmesh
