// The Reflector's text forms for a piece shape, a point and a region of a domain (guide
// ch. 12.1.2-12.1.3): "discrete @ x:5,y:5" (point counts or indices) or
// "native @ x:5,y:25" (the variables' own units).
#pragma once

#include <string>

#include "IvPBox.h"
#include "IvPDomain.h"

// A piece shape: edge lengths in points, returned as a box from 0 to length-1 on each
// dimension. Native lengths become length/step points, rounded to nearest (halves up), at
// least one. A variable left out spans its whole edge.
bool stringToPieceShape(const std::string& str, const IvPDomain& domain, IvPBox& shape,
                        std::string& error);
// A point: every variable must be given; native values snap to the nearest point.
bool stringToPoint(const std::string& str, const IvPDomain& domain, IvPBox& point,
                   std::string& error);
// A region "x:lo:hi,...": native bounds are strict (the low bound rounds up to a point, the
// high bound down); extents beyond the domain are clipped; a variable left out spans its
// whole range. An empty result is an error.
bool stringToRegion(const std::string& str, const IvPDomain& domain, IvPBox& region,
                    std::string& error);
