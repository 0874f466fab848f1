#include "LinearFit.h"

#include <Eigen/QR>

bool fitLinear(int dim, const std::vector<double>& points, const std::vector<double>& values,
               std::vector<double>& coef) {
  const int n = static_cast<int>(values.size());
  coef.assign(dim + 1, 0.0);
  if (n == 0 || static_cast<int>(points.size()) != n * dim) return false;

  // Centre the coordinates: it conditions the system and makes the constant term the mean.
  std::vector<double> mean(dim, 0.0);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < dim; ++d) mean[d] += points[i * dim + d] / n;
  std::vector<int> used;
  for (int d = 0; d < dim; ++d)
    for (int i = 0; i < n; ++i)
      if (points[i * dim + d] != points[d]) {
        used.push_back(d);
        break;
      }
  const int m = static_cast<int>(used.size());
  Eigen::MatrixXd a(n, m + 1);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) a(i, j) = points[i * dim + used[j]] - mean[used[j]];
    a(i, m) = 1.0;
    b(i) = values[i];
  }
  Eigen::VectorXd x = a.colPivHouseholderQr().solve(b);
  double constant = x(m);
  for (int j = 0; j < m; ++j) {
    coef[used[j]] = x(j);
    constant -= x(j) * mean[used[j]];
  }
  coef[dim] = constant;
  return true;
}
