// Helpers for building IvP functions: sub-domains, whole-domain boxes, uniform pieces.
#pragma once

#include <string>
#include <vector>

#include "IvPBox.h"
#include "IvPDomain.h"

// The variables of `original_domain` named in the comma-separated list, in the original's
// order. Any unknown name gives an empty domain (check with size() == 0), as the guide
// specifies; naming every variable returns the domain unchanged.
IvPDomain subDomain(IvPDomain original_domain, std::string variable_names);

// A box covering every point of the domain, with a zero interior function.
IvPBox domainToBox(const IvPDomain& domain);

// The guide's piece-count heuristic (Listing 12.1): the shape of a uniform piece that tiles
// the domain in at most max_amount pieces, keeping the aspect ratio near one. The box's
// upper bounds hold edge length - 1 on each dimension (lower bounds are 0).
IvPBox buildUniformPiece(const IvPDomain& domain, int max_amount);

// Tiles `region` with pieces of the given shape (edge lengths = shape.pt(d,1)-shape.pt(d,0)+1),
// anchored at the region's low corner; the last piece on each edge may be smaller.
std::vector<IvPBox> makeUniformTiles(const IvPBox& region, const IvPBox& shape);
