#include "BuildUtils.h"

#include <algorithm>
#include <cmath>

IvPDomain subDomain(IvPDomain original_domain, std::string variable_names) {
  std::vector<bool> keep(original_domain.size(), false);
  size_t start = 0;
  while (start <= variable_names.size()) {
    size_t end = variable_names.find(',', start);
    if (end == std::string::npos) end = variable_names.size();
    std::string name = variable_names.substr(start, end - start);
    name.erase(0, name.find_first_not_of(" \t"));
    name.erase(name.find_last_not_of(" \t") + 1);
    start = end + 1;
    if (name.empty()) continue;
    int i = original_domain.getIndex(name);
    if (i < 0) return IvPDomain();
    keep[i] = true;
  }
  IvPDomain sub;
  for (unsigned int i = 0; i < original_domain.size(); ++i)
    if (keep[i])
      sub.addDomain(original_domain.getVarName(i), original_domain.getVarLow(i),
                    original_domain.getVarHigh(i), original_domain.getVarPoints(i),
                    original_domain.getVarOptional(i));
  return sub;
}

IvPBox domainToBox(const IvPDomain& domain) {
  IvPBox box(static_cast<int>(domain.size()));
  for (unsigned int d = 0; d < domain.size(); ++d)
    box.setPTS(d, 0, static_cast<int>(domain.getVarPoints(d)) - 1);
  return box;
}

IvPBox buildUniformPiece(const IvPDomain& domain, int max_amount) {
  const int dim = static_cast<int>(domain.size());
  std::vector<int> pcs_on_edge(dim, 1);
  std::vector<bool> pcs_maxed(dim, false);
  std::vector<int> pts_on_edge(dim, 0);
  for (int d = 0; d < dim; ++d) pts_on_edge[d] = static_cast<int>(domain.getVarPoints(d));
  // A dimension with one point can take no more pieces.
  for (int d = 0; d < dim; ++d) pcs_maxed[d] = pts_on_edge[d] <= 1;

  while (!std::all_of(pcs_maxed.begin(), pcs_maxed.end(), [](bool b) { return b; })) {
    // Grow the dimension with the most points per piece. Integer division and the strict
    // '>' (first dimension wins ties) are what reproduce the guide's Tables 6 and 7.
    int augment_dim = -1;
    int biggest = -1;
    for (int d = 0; d < dim; ++d) {
      if (pcs_maxed[d]) continue;
      int ratio = pts_on_edge[d] / pcs_on_edge[d];
      if (ratio > biggest) {
        biggest = ratio;
        augment_dim = d;
      }
    }
    pcs_on_edge[augment_dim]++;
    double total = 1;
    for (int d = 0; d < dim; ++d) total *= pcs_on_edge[d];
    if (total > max_amount) {
      pcs_maxed[augment_dim] = true;
      pcs_on_edge[augment_dim]--;
    }
    if (pcs_on_edge[augment_dim] >= pts_on_edge[augment_dim]) pcs_maxed[augment_dim] = true;
  }

  IvPBox piece(dim);
  for (int d = 0; d < dim; ++d) {
    int edge = static_cast<int>(std::ceil(static_cast<double>(pts_on_edge[d]) / pcs_on_edge[d]));
    piece.setPTS(d, 0, std::max(edge, 1) - 1);
  }
  return piece;
}

std::vector<IvPBox> makeUniformTiles(const IvPBox& region, const IvPBox& shape) {
  const int dim = region.getDim();
  std::vector<IvPBox> tiles;
  if (shape.getDim() != dim) return tiles;
  std::vector<int> edge(dim), lo(dim);
  for (int d = 0; d < dim; ++d) {
    if (region.pt(d, 0) > region.pt(d, 1)) return tiles;
    edge[d] = std::max(1, shape.pt(d, 1) - shape.pt(d, 0) + 1);
    lo[d] = region.pt(d, 0);
  }
  while (true) {
    IvPBox tile(dim);
    for (int d = 0; d < dim; ++d)
      tile.setPTS(d, lo[d], std::min(lo[d] + edge[d] - 1, region.pt(d, 1)));
    tiles.push_back(tile);
    int d = 0;
    while (d < dim && lo[d] + edge[d] > region.pt(d, 1)) {
      lo[d] = region.pt(d, 0);
      ++d;
    }
    if (d == dim) break;
    lo[d] += edge[d];
  }
  return tiles;
}
