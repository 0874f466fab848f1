// The users guide's IvPBuild listings (ch. 9-13), as printed apart from typos the guide's
// PDF conversion introduced ("ZAIC.LEQ" for ZAIC_LEQ, missing semicolons). If this file
// compiles, code written from the guide builds against our headers.
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <iostream>
#include <memory>

#include "AOF.h"
#include "AOF_Gaussian.h"
#include "BuildUtils.h"
#include "OF_Coupler.h"
#include "OF_Reflector.h"
#include "ZAIC_LEQ.h"
#include "ZAIC_PEAK.h"
#include "ZAIC_Vector.h"

using namespace std;

namespace {

// Listing 10.1
IvPFunction* buildPeak() {
  IvPDomain domain;
  domain.addDomain("depth", 0, 600, 601);
  ZAIC_PEAK zaic_peak(domain, "depth");
  zaic_peak.setSummit(150);
  zaic_peak.setMinMaxUtil(20, 120);
  zaic_peak.setBaseWidth(60);
  IvPFunction* ivp_function = 0;
  if (zaic_peak.stateOK())
    ivp_function = zaic_peak.extractIvPFunction();
  else
    cout << zaic_peak.getWarnings();
  return (ivp_function);
}

// Listing 10.2
IvPFunction* buildMultiModal(IvPDomain domain, string varname) {
  ZAIC_PEAK zaic(domain, varname);
  zaic.setParams(300, 80, 100, 15, 0, 100);
  int index = zaic.addComponent();
  zaic.setParams(600, 130, 35, 30, 0, 147, index);
  zaic.setValueWrap(false);
  zaic.setSummitInsist(true);
  bool take_the_max = true;
  IvPFunction* ipf = zaic.extractIvPFunction(take_the_max);
  return (ipf);
}

// Listing 10.3
IvPFunction* buildLeq() {
  IvPDomain domain;
  domain.addVar("depth", 0, 600, 601);
  ZAIC_LEQ zaic_leq(domain, "depth");
  zaic_leq.setSummit(150);
  zaic_leq.setMinMaxUtil(20, 120);
  zaic_leq.setBaseWidth(60);
  IvPFunction* ivp_function = 0;
  if (zaic_leq.stateOK())
    ivp_function = zaic_leq.extractIvPFunction();
  else
    cout << zaic_leq.getWarnings();
  return (ivp_function);
}

// Listing 10.4
IvPFunction* buildVector() {
  IvPDomain domain;
  domain.addVar("depth", 0, 600, 601);
  ZAIC_Vector zaic_vector(domain, "depth");
  vector<double> domain_vals;
  vector<double> range_vals;
  domain_vals.push_back(100);
  range_vals.push_back(80);
  domain_vals.push_back(150);
  range_vals.push_back(15);
  domain_vals.push_back(999);
  range_vals.push_back(34);
  zaic_vector.setDomainVals(domain_vals);
  zaic_vector.setRangeVals(range_vals);
  IvPFunction* ivp_function = 0;
  if (zaic_vector.stateOK())
    ivp_function = zaic_vector.extractIvPFunction();
  else
    cout << zaic_vector.getWarnings();
  return (ivp_function);
}

// Listings 11.2-11.3, with the header's and the source's setParam signatures made to agree.
class AOF_LinearCopy : public AOF {
 public:
  AOF_LinearCopy(IvPDomain domain) : AOF(domain) {
    m_coeff = 0;
    n_coeff = 0;
    b_scalar = 0;
  };
  ~AOF_LinearCopy(){};

  double evalPoint(vector<double>);
  bool setParam(string param, double val);

 private:
  double m_coeff;
  double n_coeff;
  double b_scalar;
};

bool AOF_LinearCopy::setParam(string param, double val) {
  if (param == "mcoeff")
    m_coeff = val;
  else if (param == "ncoeff")
    n_coeff = val;
  else if (param == "bscalar")
    b_scalar = val;
  else
    return (false);
  return (true);
}

double AOF_LinearCopy::evalPoint(vector<double> point) {
  double x_val = extract("x", point);
  double y_val = extract("y", point);
  return ((m_coeff * x_val) + (n_coeff * y_val) + b_scalar);
}

// Listing 11.6
IvPFunction* buildReflector(IvPDomain ivp_domain) {
  AOF_Gaussian aof(ivp_domain);
  aof.setParam("xcent", 50);
  aof.setParam("ycent", -150);
  aof.setParam("sigma", 32.4);
  aof.setParam("range", 150);
  OF_Reflector reflector(&aof);
  int amt_created = reflector.create(1000);
  IvPFunction* ipf = reflector.extractIvPFunction();
  cout << "Pieces in the new IvPFunction: " << amt_created << endl;
  return (ipf);
}

// Listing 12.1 as the guide prints it, with its typos fixed (max_count, ix, the missing
// getVarPoints index and declarations).
IvPBox buildUniformPieceCopy(IvPDomain domain, int max_amount) {
  int dim = domain.getDim();
  vector<int> pcs_on_edge(dim, 1);
  vector<bool> pcs_maxed(dim, false);
  vector<int> pts_on_edge(dim, 0);
  for (int i = 0; i < dim; i++) pts_on_edge[i] = domain.getVarPoints(i);
  bool done = false;
  while (!done) {
    done = true;
    for (int i = 0; i < dim; i++) done = done && pcs_maxed[i];
    if (!done) {
      int augment_dim = 0;
      double biggest = 0;
      for (int d = 0; d < dim; d++) {
        if (!pcs_maxed[d]) {
          double ratio = (pts_on_edge[d] / pcs_on_edge[d]);
          if (ratio > biggest) {
            biggest = ratio;
            augment_dim = d;
          }
        }
      }
      pcs_on_edge[augment_dim]++;
      double hypothetical_total = 1;
      for (int d = 0; d < dim; d++) hypothetical_total *= pcs_on_edge[d];
      if (hypothetical_total > max_amount) {
        pcs_maxed[augment_dim] = true;
        pcs_on_edge[augment_dim]--;
      }
      if (pcs_on_edge[augment_dim] >= pts_on_edge[augment_dim]) pcs_maxed[augment_dim] = true;
    }
  }
  IvPBox uniform_piece(dim);
  for (int d = 0; d < dim; d++) {
    double edge_size = ceil(static_cast<double>(pts_on_edge[d]) / pcs_on_edge[d]);
    uniform_piece.setPTS(d, 0, edge_size - 1);
  }
  return (uniform_piece);
}

}  // namespace

BOOST_AUTO_TEST_CASE(listings_build_functions) {
  std::unique_ptr<IvPFunction> a(buildPeak()), c(buildLeq()), d(buildVector());
  BOOST_CHECK(a && c && d);
  IvPDomain x;
  x.addDomain("x", 0, 1000, 1001);
  std::unique_ptr<IvPFunction> b(buildMultiModal(x, "x"));
  BOOST_CHECK(b);
  IvPDomain g;
  g.addDomain("x", -250, 250, 501);
  g.addDomain("y", -250, 250, 501);
  std::unique_ptr<IvPFunction> r(buildReflector(g));
  BOOST_REQUIRE(r);
  BOOST_CHECK_EQUAL(r->size(), 960);
  AOF_LinearCopy lin(g);
  BOOST_CHECK(lin.setParam("mcoeff", 1));
  BOOST_CHECK_EQUAL(lin.evalPoint({3, 4}), 3);
}

BOOST_AUTO_TEST_CASE(listing_12_1_matches_our_heuristic) {
  IvPDomain d;
  d.addDomain("x", 200, 299, 1000);
  d.addDomain("y", 0, 999, 1000);
  d.addDomain("z", 0, 99, 100);
  for (int n : {100, 200, 1000, 7500})
    BOOST_CHECK(buildUniformPieceCopy(d, n) == buildUniformPiece(d, n));
}

// Listings 13.2 and 13.6: the SimpleWaypoint's domain and ZAIC + Coupler function.
BOOST_AUTO_TEST_CASE(simple_waypoint_pieces) {
  IvPDomain gdomain;
  gdomain.addDomain("course", 0, 359, 360);
  gdomain.addDomain("speed", 0, 4, 21);
  gdomain.addDomain("depth", 0, 500, 101);
  IvPDomain m_domain = subDomain(gdomain, "course,speed");
  BOOST_REQUIRE_EQUAL(m_domain.size(), 2u);

  ZAIC_PEAK spd_zaic(m_domain, "speed");
  spd_zaic.setSummit(2.0);
  spd_zaic.setPeakWidth(0.5);
  spd_zaic.setBaseWidth(1.0);
  spd_zaic.setSummitDelta(0.8);
  BOOST_REQUIRE(spd_zaic.stateOK() == true);
  ZAIC_PEAK crs_zaic(m_domain, "course");
  crs_zaic.setSummit(45);
  crs_zaic.setPeakWidth(0);
  crs_zaic.setBaseWidth(180.0);
  crs_zaic.setSummitDelta(0);
  crs_zaic.setValueWrap(true);
  BOOST_REQUIRE(crs_zaic.stateOK() == true);
  IvPFunction* spd_ipf = spd_zaic.extractIvPFunction();
  IvPFunction* crs_ipf = crs_zaic.extractIvPFunction();
  OF_Coupler coupler;
  std::unique_ptr<IvPFunction> ivp_function(coupler.couple(crs_ipf, spd_ipf, 50, 50));
  BOOST_REQUIRE(ivp_function);
  BOOST_CHECK_EQUAL(ivp_function->size(), 3 * 6);
}
