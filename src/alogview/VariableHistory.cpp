#include "VariableHistory.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace {

HistoryRow rowAt(const AlogFileIndex& log, const AlogFileIndex::Entry& e, const std::string& node,
                 double shift) {
  std::string storage;
  AlogEntry a;
  HistoryRow r{e.t + shift, node, "", "", "", ""};
  if (!log.entryAt(e.off, storage, a)) return r;
  r.var = std::string(a.var);
  const std::string src(a.src);
  const size_t colon = src.find(':');
  r.source = src.substr(0, colon);
  if (colon != std::string::npos) r.aux = src.substr(colon + 1);
  r.value = std::string(trimmedValue(a));
  return r;
}

}  // namespace

void historyRows(const AlogFileIndex& log, const std::vector<AlogFileIndex::Entry>& entries,
                 const std::string& node, double shift, double t, size_t before, size_t after,
                 std::vector<HistoryRow>& past, std::vector<HistoryRow>& future) {
  const double local = t - shift;
  const size_t n = countUpTo(entries, local);
  for (size_t i = n > before ? n - before : 0; i < n; ++i)
    past.push_back(rowAt(log, entries[i], node, shift));
  for (size_t i = n; i < entries.size() && i < n + after; ++i)
    future.push_back(rowAt(log, entries[i], node, shift));
}

PlotSeries plotSeries(const AlogFileIndex& log, const std::vector<AlogFileIndex::Entry>& entries,
                      double shift, double t0, double t1, size_t buckets) {
  PlotSeries s;
  if (buckets == 0 || !(t1 > t0)) return s;
  const double width = (t1 - t0) / double(buckets);
  std::vector<double> lo(buckets, std::numeric_limits<double>::infinity());
  std::vector<double> hi(buckets, -std::numeric_limits<double>::infinity());
  std::string storage;
  AlogEntry a;
  for (const AlogFileIndex::Entry& e : entries) {
    const double t = e.t + shift;
    if (t < t0 || t > t1) continue;
    double v = 0;
    if (!log.entryAt(e.off, storage, a) || !numericValue(a, v)) continue;
    const size_t b = std::min(buckets - 1, static_cast<size_t>((t - t0) / width));
    lo[b] = std::min(lo[b], v);
    hi[b] = std::max(hi[b], v);
  }
  bool any = false;
  for (size_t b = 0; b < buckets; ++b) {
    if (!std::isfinite(lo[b])) continue;
    s.t.push_back(t0 + width * double(b));
    s.lo.push_back(lo[b]);
    s.hi.push_back(hi[b]);
    s.min = any ? std::min(s.min, lo[b]) : lo[b];
    s.max = any ? std::max(s.max, hi[b]) : hi[b];
    any = true;
  }
  return s;
}
