// A formulation is a choice of two forms: (div u, grad p), written "B,C" (Table II order).
//
// Table II of Colagrossi et al. (2009) and what fsq-sph does with each row:
//   div   grad   consistent  PVW (h>0)  momenta  surface terms needed   fsq-sph
//   full  full   No          No         No       yes                    refused
//   S     S      Yes         No         No       yes (div S = full/G)   refused
//   B     std    No          No         No       no                     "B,std" (the paper's
//                                                                        row "B, <grad p>" without
//                                                                        its surface term)
//   B     S      Yes         No         No       no                     "B,S"
//   B     D      No          No         Yes      no                     "B,D"
//   C     C      No          Yes        Yes      no                     "C,C"
//   D     D      No          Yes        Yes      no                     "D,D"
//   B     B      No          Yes        Yes      no                     "B,B" (classical)
//   B     C      Yes         No         Yes      no                     "B,C" (paper's Fig. 4)
// Any other combination of the available forms (div B, C, D; grad std, B, S, C, D) is accepted
// too; table_row() says whether a pair is one of Table II's.
#pragma once

#include <string>

#include "fsq/sph/operators.hpp"

namespace fsq::sph {

struct Formulation {
  DivForm div;
  GradForm grad;

  std::string name() const;  ///< "B,C"
  /// Momentum-conserving gradient (pair-antisymmetric coefficient): B, C, D.
  bool conserves_momenta() const;
  /// Adjoint pair (discrete PVW: sum V u.G(p) = -sum V p D(u)): (B,B), (C,C), (D,D).
  bool is_adjoint() const;
  /// 1-based row of Table II, or 0 if the pair is not in the table.
  int table_row() const;
};

/// Parses "div,grad" (spaces allowed, case-sensitive names). Throws std::invalid_argument with a
/// message naming the form and why it is refused.
Formulation parse_formulation(const std::string& text);

}  // namespace fsq::sph
