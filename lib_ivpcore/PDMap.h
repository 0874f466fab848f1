// The pieces of one piecewise-linear function.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "IvPBox.h"
#include "IvPDomain.h"
#include "PieceIndex.h"

// A domain plus the boxes that, together, should cover every point of it exactly once.
// Box coordinates are indices into this map's own domain (which may be a sub-domain of the
// helm's). updateGrid() builds the PieceIndex that point lookup and the solver use; until
// then lookup scans the boxes. Builders call it once the pieces are final.
class PDMap {
 public:
  explicit PDMap(const IvPDomain& domain) : m_domain(domain) {}
  PDMap(const PDMap& other);
  PDMap& operator=(const PDMap& other);

  const IvPDomain& getDomain() const { return m_domain; }
  int getDim() const { return static_cast<int>(m_domain.size()); }
  int size() const { return static_cast<int>(m_boxes.size()); }

  void addBox(IvPBox box) {
    m_boxes.push_back(std::move(box));
    m_index.reset();
  }
  void reserve(size_t n) { m_boxes.reserve(n); }
  const IvPBox& bx(int i) const { return m_boxes[i]; }
  // Editing a box drops the index; call updateGrid() again before fast lookups. (A separate
  // name, so that reading through a non-const map never drops it by accident.)
  IvPBox& editBox(int i) {
    m_index.reset();
    return m_boxes[i];
  }
  const std::vector<IvPBox>& boxes() const { return m_boxes; }

  void updateGrid();
  // Null until updateGrid() (and again after an edit).
  const PieceIndex* getIndex() const { return m_index.get(); }
  // Piece containing the point (indices, one per variable), -1 when none.
  int findPiece(const int* point) const;
  bool evalPoint(const std::vector<int>& point, double& value) const;

  // Extremes of the interior functions over their boxes (0 for an empty map).
  double getMinWT() const;
  double getMaxWT() const;

  // The grid element the original's uniform builders record with a function (the `G`
  // section of its BHV_IPF text): the upper corner of one grid cell, in point indices per
  // variable. Empty means one cell over the whole domain, which is what our builders imply.
  // Our PieceIndex chooses its own cells; this only travels with the text form, so that a
  // function read from the original's log is written back as it was.
  void setGridElement(std::vector<int> upper) { m_grid_element = std::move(upper); }
  const std::vector<int>& getGridElement() const { return m_grid_element; }

  // Checks that every box has the domain's dimension and lies inside the domain.
  bool checkBounds(std::string& why) const;
  // checkBounds, and, when the domain has at most max_points points, that every point is
  // covered exactly once.
  bool checkCoverage(std::string& why, double max_points = 4e6) const;

 private:
  IvPDomain m_domain;
  std::vector<IvPBox> m_boxes;
  std::vector<int> m_grid_element;
  std::unique_ptr<PieceIndex> m_index;
};
