// What a behavior hands the helm: a piecewise-linear function with a priority weight.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "PDMap.h"

// A PDMap plus the priority weight the solver multiplies it by and a free-form context
// string (the producing behavior's name, for logs). Behaviors create these on the heap and
// the helm deletes them, as the users guide describes.
class IvPFunction {
 public:
  // Takes ownership of the map; a null map gives a function with no pieces.
  explicit IvPFunction(PDMap* pdmap);
  IvPFunction(const IvPFunction&) = delete;
  IvPFunction& operator=(const IvPFunction&) = delete;

  IvPFunction* copy() const;

  void setPWT(double pwt) { m_pwt = pwt; }
  double getPWT() const { return m_pwt; }
  void setContextStr(const std::string& context) { m_context = context; }
  std::string getContextStr() const { return m_context; }

  PDMap* getPDMap() { return m_pdmap.get(); }
  const PDMap* getPDMap() const { return m_pdmap.get(); }
  const IvPDomain& getDomain() const { return m_pdmap->getDomain(); }
  int getDim() const { return m_pdmap->getDim(); }
  std::string getVarName(int i) const { return getDomain().getVarName(i); }
  // Number of pieces.
  int size() const { return m_pdmap->size(); }

  // Unweighted value at a point given as indices (or native values, snapped to the nearest
  // point) in this function's variable order. False when the point lies in no piece.
  bool evalIndexPoint(const std::vector<int>& point, double& value) const;
  bool evalPoint(const std::vector<double>& native, double& value) const;

 private:
  std::unique_ptr<PDMap> m_pdmap;
  double m_pwt = 1;
  std::string m_context;
};
