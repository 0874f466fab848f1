// Angle conventions of the marine stack: headings are compass degrees (0 = north = +y,
// 90 = east = +x, clockwise); "radians" angles are the math frame (0 = +x, counter-clockwise).
#pragma once

double angle360(double degrees);  // into [0, 360)
double angle180(double degrees);  // into (-180, 180]
double degToRadians(double degrees);
double radToDegrees(double radians);
double radAngleWrap(double radians);  // into (-pi, pi]

// Compass heading (degrees) <-> math-frame angle (radians); NAV_YAW uses the latter.
double headingToRadians(double heading);
double radToHeading(double radians);

// Compass bearing in [0,360) from (xa,ya) to (xb,yb); 0 when the points coincide.
double relAng(double xa, double ya, double xb, double yb);

// Smallest absolute difference of two headings, in [0,180].
double angleDiff(double a, double b);
// Signed turn from heading a to heading b, in (-180,180] (positive = clockwise/starboard).
double headingDelta(double a, double b);
// Difference of two headings regardless of direction of travel, in [0,90].
double aspectDiff(double a, double b);
// True if heading q lies on the smaller arc between headings a and b (ends included).
bool containsAngle(double a, double b, double q);

// Component of a velocity (heading, speed) along a given heading.
double speedInHeading(double heading, double speed, double along);
// Mean of two headings by summing unit vectors, so 359 and 1 average to 0, not 180.
double headingAverage(double a, double b);
