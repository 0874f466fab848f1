// The underlying ("actual") objective function that the Reflector approximates.
#pragma once

#include <string>
#include <vector>

#include "IvPBox.h"
#include "IvPDomain.h"

// Behavior authors subclass this and implement evalPoint(); the build tools only sample it.
// The signatures follow the users guide (ch. 11.2) so its AOF examples compile unchanged.
class AOF {
 public:
  AOF(IvPDomain domain) : m_domain(domain) {}
  virtual ~AOF() = default;

  // The utility of a candidate decision: native values, one per domain variable, in domain
  // order (use extract() to pick one by name).
  virtual double evalPoint(std::vector<double> point) = 0;
  virtual bool setParam(std::string, double) { return false; }
  virtual bool setParam(std::string, std::string) { return false; }
  virtual bool initialize() { return true; }

  // Value of the named variable in a point; 0 if the domain has no such variable.
  double extract(const std::string& var, const std::vector<double>& point) const;
  IvPDomain getDomain() const { return m_domain; }

 protected:
  IvPDomain m_domain;
};
