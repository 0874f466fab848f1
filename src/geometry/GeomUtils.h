// Plane geometry on raw coordinates, shared by the XY classes and the behaviors.
// Headings are compass degrees (see AngleUtils.h).
#pragma once

double distPointToPoint(double x1, double y1, double x2, double y2);
// Distance from (px,py) to the segment (x1,y1)-(x2,y2).
double distPointToSeg(double x1, double y1, double x2, double y2, double px, double py);
// Distance from (px,py) travelling along heading `ang` until it meets the segment; -1 if
// the ray misses it.
double distPointToSeg(double x1, double y1, double x2, double y2, double px, double py, double ang);
// Distance from (px,py) to the infinite line through (x1,y1),(x2,y2).
double distPointToLine(double x1, double y1, double x2, double y2, double px, double py);
double distSegToSeg(double x1, double y1, double x2, double y2, double x3, double y3, double x4,
                    double y4);

// Closest point on the segment to (qx,qy).
void perpSegIntPt(double x1, double y1, double x2, double y2, double qx, double qy, double& rx,
                  double& ry);
// Closest point on the infinite line to (qx,qy).
void perpLineIntPt(double x1, double y1, double x2, double y2, double qx, double qy, double& rx,
                   double& ry);

// True if the two segments share at least one point (touching counts).
bool segmentsCross(double x1, double y1, double x2, double y2, double x3, double y3, double x4,
                   double y4);
// Intersection point of two segments; false if they do not meet (for overlapping collinear
// segments, the overlap's point nearest (x1,y1)).
bool segmentsIntersect(double x1, double y1, double x2, double y2, double x3, double y3, double x4,
                       double y4, double& ix, double& iy);
// Intersection of two infinite lines; false if parallel.
bool linesCross(double x1, double y1, double x2, double y2, double x3, double y3, double x4,
                double y4, double& ix, double& iy);
// Where the ray from (rx,ry) along heading `ang` first meets the segment; false if never.
bool raySegIntersect(double rx, double ry, double ang, double x1, double y1, double x2, double y2,
                     double& ix, double& iy);

// The point `dist` metres from (cx,cy) along heading `ang`.
void projectPoint(double ang, double dist, double cx, double cy, double& rx, double& ry);

// Sum of two (heading, magnitude) vectors.
void addVectors(double deg1, double mag1, double deg2, double mag2, double& rdeg, double& rmag);

// Twice the signed area of triangle a,b,c: positive when a->b->c turns counter-clockwise.
double signedArea2(double ax, double ay, double bx, double by, double cx, double cy);
