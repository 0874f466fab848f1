// Parsers from the string formats of users guide ch. 71 to geometry objects. Every parser
// accepts any documented input form and returns an object whose valid() is false (or an
// empty polygon/seglist) on bad input; none throws.
#pragma once

#include <string>

#include "XYCircle.h"
#include "XYMarker.h"
#include "XYPoint.h"
#include "XYPolygon.h"
#include "XYSegList.h"
#include "XYSeglr.h"
#include "XYVector.h"

XYPoint string_to_point(const std::string& spec);
// Vertex list ("pts={..}" or "x,y:x,y") or the lawnmower format.
XYSegList string_to_seglist(const std::string& spec);
// Vertex list, legacy colon form, radial or ellipse format; empty unless convex.
XYPolygon string_to_poly(const std::string& spec);
// As string_to_poly, but any simple (non-self-crossing) polygon is accepted.
XYPolygon string_to_poly_general(const std::string& spec);
XYCircle string_to_circle(const std::string& spec);
XYVector string_to_vector(const std::string& spec);
XYSeglr string_to_seglr(const std::string& spec);
XYMarker string_to_marker(const std::string& spec);

// The original library's names, kept so code written against the guide compiles.
inline XYPoint string2Point(const std::string& s) { return string_to_point(s); }
inline XYSegList string2SegList(const std::string& s) { return string_to_seglist(s); }
inline XYPolygon string2Poly(const std::string& s) { return string_to_poly(s); }
inline XYCircle string2Circle(const std::string& s) { return string_to_circle(s); }
inline XYVector string2Vector(const std::string& s) { return string_to_vector(s); }
inline XYSeglr string2Seglr(const std::string& s) { return string_to_seglr(s); }
inline XYMarker string2Marker(const std::string& s) { return string_to_marker(s); }
