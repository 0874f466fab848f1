// Least-squares linear fits for pieces of a function.
#pragma once

#include <vector>

// Fits value ~ c_0*x_0 + ... + c_{dim-1}*x_{dim-1} + c_dim to n samples (points: n*dim
// values, row by row). Dimensions along which all samples agree get a zero coefficient, so
// thin pieces (one point wide) fit without a singular system. Returns false for n == 0.
bool fitLinear(int dim, const std::vector<double>& points, const std::vector<double>& values,
               std::vector<double>& coef);
