// The decision space shared by the helm, its behaviors and the solver.
#pragma once

#include <string>
#include <vector>

// An ordered list of named variables, each taking `points` evenly spaced values from `low`
// to `high`. Points are addressed by index 0..points-1; index k means low + k * delta.
class IvPDomain {
 public:
  // Appends a variable. Returns false and leaves the domain unchanged for an empty or
  // duplicate name, non-finite bounds, low > high, zero or more than 2^31-1 points, or a
  // single point with low != high. An optional variable may be left undecided by the solver.
  bool addDomain(const std::string& name, double low, double high, unsigned int points,
                 bool optional = false);
  // The guide's listings use both names for the same operation.
  bool addVar(const std::string& name, double low, double high, unsigned int points,
              bool optional = false) {
    return addDomain(name, low, high, points, optional);
  }
  void clear() { m_vars.clear(); }

  unsigned int size() const { return static_cast<unsigned int>(m_vars.size()); }
  unsigned int getDim() const { return size(); }
  bool hasDomain(const std::string& name) const { return getIndex(name) >= 0; }
  // Position of the named variable, -1 when absent.
  int getIndex(const std::string& name) const;
  int getVarIndex(const std::string& name) const { return getIndex(name); }

  // Accessors by position; out-of-range positions give "" / 0 / false.
  std::string getVarName(unsigned int i) const;
  double getVarLow(unsigned int i) const;
  double getVarHigh(unsigned int i) const;
  double getVarDelta(unsigned int i) const;  // 0 for a single-point variable
  unsigned int getVarPoints(unsigned int i) const;
  bool getVarOptional(unsigned int i) const;
  bool setVarOptional(const std::string& name, bool optional);

  // Native value at point `index` of variable i (index is clipped to the variable's range).
  double getVal(unsigned int i, int index) const;
  // Index of a native value, clipped to the range. snap: 0 = round down, 1 = nearest
  // (halves round up), 2 = round up.
  unsigned int getDiscreteVal(unsigned int i, double value, int snap = 1) const;

  // Number of points in the whole space (a double: it overflows integers easily).
  double getTotalPts() const;

  // Same variables, order, extents and optional flags (extents compared to 1e-9 relative).
  bool operator==(const IvPDomain& other) const;
  bool operator!=(const IvPDomain& other) const { return !(*this == other); }
  // True when variable i here and variable j of `other` have the same name and extents.
  bool sameVar(unsigned int i, const IvPDomain& other, unsigned int j) const;

 private:
  struct Var {
    std::string name;
    double low = 0;
    double high = 0;
    double delta = 0;
    unsigned int points = 0;
    bool optional = false;
  };
  std::vector<Var> m_vars;
};
