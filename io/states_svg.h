// The pictures of `fineplan states --svg DIR` (thesis chapter 5 as drawn in
// figs. 7.19-7.26), drawn in doubles from the exact data:
//   dr_dc_sNNN.svg: the (x, y) slice of one state of each dimension (C-face,
//     C-edge, C-vertex; the goal's state first) at a rational orientation of
//     one of its realization pieces (a cell's sample or an end of its range):
//     the static objects, the C-obstacle boundary of the slice with the
//     state's own elements (its nominal realization there), DR (the
//     intersection over the contacts of CUr cut at phi, and its union over
//     the piece's cell, dashed) and DC (the intersection of the CU cuts at
//     phi); figs. 7.19-7.21, 7.23.
//   dgr_sNNN.svg: for every state, one piece's nominal DGr_n and uncertain DGr
//     in the dual plane (STATES.md F8: g = (f_x, f_y, f_tau) is the point
//     d = J(f_x, f_y) / (rho f_tau) with the sign of f_tau; its line of action
//     is {x : d . x = -1}), with the dual lines of the moving part's vertices;
//     fig. 7.22.
//   dg_sNNN.svg: the same piece's force domain DGr ⊕ Ug(0) cut at three
//     values of f_tau, in the (f_x, f_y) plane, with Ug(0) and the threshold
//     circle H_f (figs. 7.24-7.26 draw its surfaces M_R and M).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "states/observation.h"
#include "states/reaction.h"

namespace fineplan {

// (file name, SVG text) of every picture; `nominal` is nominal_reactions of
// the model's topology (by state id).
std::vector<std::pair<std::string, std::string>> states_pictures(
    const StateModel& observable, const std::vector<std::vector<ReactionPiece>>& nominal);

}  // namespace fineplan
