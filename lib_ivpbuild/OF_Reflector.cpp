#include "OF_Reflector.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <queue>

#include "BuildUtils.h"
#include "DomainStrings.h"
#include "LinearFit.h"

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool parseNumber(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end && *end == '\0' && std::isfinite(v);
}

// Runs fn(point) over every index point of the box [lo, hi] given per dimension.
template <class Fn>
void forEachPoint(const std::vector<int>& lo, const std::vector<int>& hi, Fn&& fn) {
  std::vector<int> p = lo;
  const size_t dim = lo.size();
  while (true) {
    fn(p);
    size_t d = 0;
    while (d < dim && p[d] == hi[d]) {
      p[d] = lo[d];
      ++d;
    }
    if (d == dim) return;
    ++p[d];
  }
}

// Max-first queue of piece ids; equal keys pop the oldest piece first, for determinism.
struct Ranked {
  double key;
  int id;
  bool operator<(const Ranked& o) const { return key < o.key || (key == o.key && id > o.id); }
};

}  // namespace

OF_Reflector::OF_Reflector(AOF* aof) : m_aof(aof) {
  if (!aof) {
    fatal("null AOF");
    return;
  }
  m_domain = aof->getDomain();
  if (m_domain.size() == 0) fatal("the AOF's domain is empty");
}

bool OF_Reflector::fatal(const std::string& msg) {
  if (!m_warnings.empty()) m_warnings += " # ";
  m_warnings += msg;
  m_state_ok = false;
  return false;
}

bool OF_Reflector::setNumeric(const std::string& param, double value) {
  const bool whole = value == std::floor(value) && std::fabs(value) < 2e9;
  if (param == "smart_thresh") {
    if (value < 0) return fatal("smart_thresh must be >= 0");
    m_smart_thresh = value;
    return true;
  }
  if (!whole || value < 0) return fatal(param + " must be a non-negative whole number");
  const int n = static_cast<int>(value);
  if (param == "uniform_amount") {
    if (n < 1) return fatal("uniform_amount must be at least 1");
    m_uniform_amount = n;
  } else if (param == "smart_amount") {
    m_smart_amount = n;
  } else if (param == "smart_percent") {
    m_smart_percent = n;
  } else if (param == "auto_peak_max_pcs") {
    m_auto_peak_max_pcs = n;
  } else {
    return fatal("unknown numeric parameter '" + param + "'");
  }
  return true;
}

bool OF_Reflector::setParam(std::string param, double value) {
  return setNumeric(lower(param), value);
}

bool OF_Reflector::setParam(std::string param, std::string value) {
  param = lower(param);
  std::string error;
  if (param == "uniform_piece") {
    IvPBox shape;
    if (!stringToPieceShape(value, m_domain, shape, error)) return fatal("uniform_piece: " + error);
    m_uniform_piece = shape;
    m_have_uniform_piece = true;
    return true;
  }
  if (param == "refine_region") {
    IvPBox region;
    if (!stringToRegion(value, m_domain, region, error)) return fatal("refine_region: " + error);
    m_pending_region = region;
    m_have_region = true;
    return true;
  }
  if (param == "refine_piece") {
    if (!m_have_region) return fatal("refine_piece given without a refine_region before it");
    IvPBox shape;
    if (!stringToPieceShape(value, m_domain, shape, error)) return fatal("refine_piece: " + error);
    m_refines.emplace_back(m_pending_region, shape);
    m_have_region = false;
    return true;
  }
  if (param == "refine_point") {
    IvPBox point;
    if (!stringToPoint(value, m_domain, point, error)) return fatal("refine_point: " + error);
    m_refine_points.push_back(point);
    return true;
  }
  if (param == "strict_range" || param == "auto_peak") {
    const std::string v = lower(value);
    if (v != "true" && v != "false") return fatal(param + " must be true or false");
    (param == "strict_range" ? m_strict_range : m_auto_peak) = (v == "true");
    return true;
  }
  double number = 0;
  if (!parseNumber(value, number)) return fatal("bad value '" + value + "' for " + param);
  return setNumeric(param, number);
}

bool OF_Reflector::fit(Piece& piece) {
  const IvPBox& box = piece.box;
  const int dim = box.getDim();
  // Samples: the corners and the middle (2k+1 points for k <= 2, as the guide describes).
  // Beyond two dimensions the corners multiply, so the middle plus the two ends of each
  // axis through it are used instead: still 2k+1 points, enough for a linear fit.
  std::vector<std::vector<int>> samples;
  std::vector<int> mid(dim);
  for (int d = 0; d < dim; ++d) mid[d] = (box.pt(d, 0) + box.pt(d, 1)) / 2;
  if (dim <= 2) {
    std::vector<int> lo(dim, 0), hi(dim, 1);
    forEachPoint(lo, hi, [&](const std::vector<int>& c) {
      std::vector<int> p(dim);
      for (int d = 0; d < dim; ++d) p[d] = box.pt(d, c[d]);
      samples.push_back(p);
    });
  } else {
    for (int d = 0; d < dim; ++d)
      for (int b = 0; b < 2; ++b) {
        std::vector<int> p = mid;
        p[d] = box.pt(d, b);
        samples.push_back(p);
      }
  }
  samples.push_back(mid);

  std::vector<double> coords, values;
  std::vector<double> native(dim);
  for (const std::vector<int>& p : samples) {
    for (int d = 0; d < dim; ++d) {
      native[d] = m_domain.getVal(d, p[d]);
      coords.push_back(p[d]);
    }
    const double v = m_aof->evalPoint(native);
    if (!std::isfinite(v)) return fatal("the AOF returned a non-finite value");
    values.push_back(v);
  }
  std::vector<double> coef;
  fitLinear(dim, coords, values, coef);

  if (m_strict_range) {
    // Keep the plane's range over the box inside the sampled range by pulling its centre
    // value into range and flattening its slopes as much as needed.
    const double vlo = *std::min_element(values.begin(), values.end());
    const double vhi = *std::max_element(values.begin(), values.end());
    double centre = coef[dim], spread = 0, slope_at_centre = 0;
    for (int d = 0; d < dim; ++d) {
      const double c = 0.5 * (box.pt(d, 0) + box.pt(d, 1));
      slope_at_centre += coef[d] * c;
      spread += std::fabs(coef[d]) * 0.5 * (box.pt(d, 1) - box.pt(d, 0));
    }
    centre += slope_at_centre;
    if (centre - spread < vlo || centre + spread > vhi) {
      const double fc = std::clamp(centre, vlo, vhi);
      double s = 1;
      if (spread > 0) s = std::clamp(std::min((vhi - fc) / spread, (fc - vlo) / spread), 0.0, 1.0);
      for (int d = 0; d < dim; ++d) coef[d] *= s;
      coef[dim] = fc - s * slope_at_centre;
    }
  }
  piece.box.setWTS(coef);
  double sq = 0;
  for (size_t i = 0; i < samples.size(); ++i) {
    const double r = piece.box.ptVal(samples[i].data()) - values[i];
    sq += r * r;
  }
  piece.score = std::sqrt(sq);
  return true;
}

int OF_Reflector::addPiece(const IvPBox& box) {
  Piece piece;
  piece.box = box;
  fit(piece);
  m_pieces.push_back(std::move(piece));
  return static_cast<int>(m_pieces.size()) - 1;
}

int OF_Reflector::alivePieces() const {
  return static_cast<int>(
      std::count_if(m_pieces.begin(), m_pieces.end(), [](const Piece& p) { return p.alive; }));
}

void OF_Reflector::refineRegion(const IvPBox& region, const IvPBox& shape) {
  const int dim = region.getDim();
  const size_t existing = m_pieces.size();
  // Every piece meeting the region gives up the part inside it; the parts outside stay as
  // pieces of their own, sliced off one dimension at a time.
  for (size_t i = 0; i < existing && m_state_ok; ++i) {
    if (!m_pieces[i].alive || !m_pieces[i].box.intersects(region)) continue;
    m_pieces[i].alive = false;
    IvPBox rest = m_pieces[i].box;  // a copy: addPiece may reallocate m_pieces
    for (int d = 0; d < dim; ++d) {
      if (rest.pt(d, 0) < region.pt(d, 0)) {
        IvPBox slab = rest;
        slab.setPTS(d, rest.pt(d, 0), region.pt(d, 0) - 1);
        addPiece(slab);
        rest.setPTS(d, region.pt(d, 0), rest.pt(d, 1));
      }
      if (rest.pt(d, 1) > region.pt(d, 1)) {
        IvPBox slab = rest;
        slab.setPTS(d, region.pt(d, 1) + 1, rest.pt(d, 1));
        addPiece(slab);
        rest.setPTS(d, rest.pt(d, 0), region.pt(d, 1));
      }
    }
  }
  // The region itself is then tiled afresh with the refinement piece.
  for (const IvPBox& tile : makeUniformTiles(region, shape)) {
    if (!m_state_ok) return;
    addPiece(tile);
  }
}

void OF_Reflector::split(int id, int& low_half, int& high_half) {
  m_pieces[id].alive = false;
  const IvPBox box = m_pieces[id].box;
  int longest = 0;
  for (int d = 1; d < box.getDim(); ++d)
    if (box.extent(d) > box.extent(longest)) longest = d;
  const int cut = box.pt(longest, 0) + box.extent(longest) / 2;
  IvPBox a = box, b = box;
  a.setPTS(longest, box.pt(longest, 0), cut - 1);
  b.setPTS(longest, cut, box.pt(longest, 1));
  low_half = addPiece(a);
  high_half = addPiece(b);
}

void OF_Reflector::smartRefine(int amount, double thresh) {
  std::priority_queue<Ranked> queue;
  for (size_t i = 0; i < m_pieces.size(); ++i)
    if (m_pieces[i].alive && !m_pieces[i].box.isPoint())
      queue.push({m_pieces[i].score, static_cast<int>(i)});
  int added = 0;
  while (added < amount && !queue.empty() && m_state_ok) {
    Ranked top = queue.top();
    queue.pop();
    if (top.key < thresh || top.key == 0) break;  // nothing left that fits badly
    int a = 0, b = 0;
    split(top.id, a, b);
    ++added;
    for (int id : {a, b})
      if (!m_pieces[id].box.isPoint()) queue.push({m_pieces[id].score, id});
  }
}

void OF_Reflector::autoPeak(int max_pieces) {
  std::priority_queue<Ranked> queue;
  for (size_t i = 0; i < m_pieces.size(); ++i)
    if (m_pieces[i].alive) queue.push({m_pieces[i].box.maxVal(), static_cast<int>(i)});
  int added = 0;
  while (!queue.empty() && m_state_ok) {
    Ranked top = queue.top();
    if (m_pieces[top.id].box.isPoint()) break;
    if (max_pieces >= 0 && added >= max_pieces) break;
    queue.pop();
    int a = 0, b = 0;
    split(top.id, a, b);
    ++added;
    queue.push({m_pieces[a].box.maxVal(), a});
    queue.push({m_pieces[b].box.maxVal(), b});
  }
}

int OF_Reflector::create(int unif_amount, int smart_amount, double smart_thresh) {
  if (unif_amount >= 1) m_uniform_amount = unif_amount;
  if (smart_amount >= 0) m_smart_amount = smart_amount;
  if (smart_thresh >= 0) m_smart_thresh = smart_thresh;
  return create();
}

int OF_Reflector::create(int pieces) {
  m_pieces.clear();
  m_have_function = false;
  if (!m_state_ok) return 0;
  if (pieces >= 1) m_uniform_amount = pieces;

  // Phase 1: uniform pieces from an explicit shape, a piece count, or else one piece.
  const IvPBox whole = domainToBox(m_domain);
  if (m_have_uniform_piece)
    m_used_piece = m_uniform_piece;
  else if (m_uniform_amount >= 1)
    m_used_piece = buildUniformPiece(m_domain, m_uniform_amount);
  else
    m_used_piece = whole;
  for (const IvPBox& tile : makeUniformTiles(whole, m_used_piece)) {
    addPiece(tile);
    if (!m_state_ok) return 0;
  }

  // Phase 2: directed refinement.
  for (const auto& [region, shape] : m_refines) refineRegion(region, shape);
  IvPBox unit(static_cast<int>(m_domain.size()));
  for (const IvPBox& point : m_refine_points) refineRegion(point, unit);

  // Phase 3: smart refinement.
  const int smart = m_smart_amount > 0 ? m_smart_amount : alivePieces() * m_smart_percent / 100;
  if (smart > 0) smartRefine(smart, m_smart_thresh);

  // Phase 4: auto-peak.
  if (m_auto_peak) autoPeak(m_auto_peak_max_pcs);

  if (!m_state_ok) {
    m_pieces.clear();
    return 0;
  }
  m_have_function = true;
  return alivePieces();
}

IvPFunction* OF_Reflector::extractIvPFunction() {
  if (!m_state_ok || !m_have_function) return nullptr;
  auto* map = new PDMap(m_domain);
  map->reserve(m_pieces.size());
  for (Piece& p : m_pieces)
    if (p.alive) map->addBox(std::move(p.box));
  map->updateGrid();
  m_pieces.clear();
  m_have_function = false;
  return new IvPFunction(map);
}
