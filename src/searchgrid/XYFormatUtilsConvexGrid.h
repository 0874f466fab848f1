// The grid string of users guide 60.2.3 back into a grid: the form XYConvexGrid::get_spec()
// writes, which is also what pSearchGrid's grid_config lines make once joined with commas:
//   pts={-50,-40:-10,0:180,0:180,-150:-50,-150},cell_size=5,cell_vars=x:0:y:0,
//   cell_min=x:0,cell_max=x:10,cell=211:x:50,label=psg
// Components may come in any order; without cell_vars the grid has none.
#pragma once

#include <string>

#include "XYConvexGrid.h"

// An invalid (empty) grid on bad input, with `error` (if given) saying why.
XYConvexGrid string2ConvexGrid(const std::string& spec, std::string* error = nullptr);
