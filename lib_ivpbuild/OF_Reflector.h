// Builds an N-variable IvP function approximating an AOF (guide ch. 11-12).
#pragma once

#include <string>
#include <vector>

#include "AOF.h"
#include "IvPBox.h"
#include "IvPFunction.h"

// create() runs the reflector-script: (1) uniform pieces, always; (2) directed refinement:
// each queued refine_region is re-tiled with its refine_piece, and each refine_point (which
// the guide lists but never explains) is made a one-point piece of its own; (3) smart refinement
// (split the worst-fitting pieces) if smart_amount or smart_percent is set; (4) auto-peak
// (split the piece holding the maximum until it is a single point) if auto_peak is true.
// Each piece's linear function is a least-squares fit to the AOF at its corners and middle.
//
// Errors follow the ZAIC model: a fatal error (bad parameter, null AOF, AOF returning a
// non-finite value) is permanent, create() returns 0 and extraction gives null.
class OF_Reflector {
 public:
  explicit OF_Reflector(AOF* aof);

  // uniform_amount, uniform_piece, strict_range, refine_region, refine_piece, refine_point,
  // smart_amount, smart_percent, smart_thresh, auto_peak, auto_peak_max_pcs (ch. 11.4).
  // An unknown name or a bad value is fatal and returns false.
  bool setParam(std::string param, std::string value);
  // The numeric parameters, as a convenience.
  bool setParam(std::string param, double value);

  // Runs the script; returns the number of pieces made, 0 on failure. pieces >= 1 overrides
  // uniform_amount (an explicit uniform_piece still wins over both).
  int create(int pieces = -1);
  // create(uniform_amount, smart_amount, smart_thresh), overriding earlier setParam values.
  int create(int unif_amount, int smart_amount, double smart_thresh);

  // The function built by the last create() (caller owns it); null if there is none. The
  // Reflector gives it up: a second call returns null until create() runs again.
  IvPFunction* extractIvPFunction();

  std::string getWarnings() const { return m_warnings; }
  bool stateOK() const { return m_state_ok; }
  // The uniform piece shape the last create() used (edge length - 1 in each upper bound).
  IvPBox getUniformPiece() const { return m_used_piece; }

 private:
  struct Piece {
    IvPBox box;
    double score = 0;  // regression score: root of the summed squared fit residuals
    bool alive = true;
  };

  bool fatal(const std::string& msg);
  bool setNumeric(const std::string& param, double value);
  int addPiece(const IvPBox& box);
  bool fit(Piece& piece);
  void refineRegion(const IvPBox& region, const IvPBox& shape);
  void smartRefine(int amount, double thresh);
  void autoPeak(int max_pieces);
  void split(int id, int& low_half, int& high_half);
  int alivePieces() const;

  AOF* m_aof;
  IvPDomain m_domain;

  int m_uniform_amount = 0;
  bool m_have_uniform_piece = false;
  IvPBox m_uniform_piece;
  bool m_strict_range = true;
  std::vector<std::pair<IvPBox, IvPBox>> m_refines;  // region, piece shape
  bool m_have_region = false;
  IvPBox m_pending_region;
  std::vector<IvPBox> m_refine_points;
  int m_smart_amount = 0;
  int m_smart_percent = 0;
  double m_smart_thresh = 0;
  bool m_auto_peak = false;
  int m_auto_peak_max_pcs = -1;  // no limit

  std::vector<Piece> m_pieces;
  IvPBox m_used_piece;
  bool m_have_function = false;
  std::string m_warnings;
  bool m_state_ok = true;
};
